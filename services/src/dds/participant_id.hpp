#pragma once
// Which participant id a new participant takes, so that it never inherits the shared-memory
// ports of a process that was killed (docs/middleware.md, "In a killed process's place").
//
// Fast DDS 2.9.1 gives a participant whose id is left automatic the ports of the lowest id
// whose ports are free, and a shared-memory port whose reader was SIGKILLed counts as free: the
// newcomer deletes the dead port's segment and makes a new one of the same name. A living peer
// that still has the old segment mapped keeps writing into it unless its health check saw the
// reader die, which it does only for a reader that died waiting for data (eProsima/Fast-DDS
// PR 4728 fixes it upstream). The newcomer then hears nothing from that peer, for ever. So we
// choose the id ourselves: the lowest one whose ports no process holds and none left behind.
//
// Free of Fast DDS: it reads the lock files the shared-memory transport keeps beside each port
// (`<dir>/fastrtps_port<N>_el`, flock-ed for as long as the port's reader lives).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>

namespace duo::services::participant_id {

//! The RTPS port mapping (DDS-RTPS 9.6.1.1), as Fast DDS's PortParameters: a participant `p`
//! of domain `d` listens for discovery on base + domain_gain d + offset_d1 + participant_gain p
//! and for user data on ... + offset_d3 + participant_gain p.
struct PortMapping {
  std::uint32_t base = 7400;
  std::uint32_t domain_gain = 250;
  std::uint32_t participant_gain = 2;
  std::uint32_t offset_d1 = 10;
  std::uint32_t offset_d3 = 11;

  std::uint32_t discovery_port(std::uint32_t domain, std::uint32_t participant) const;
  std::uint32_t user_port(std::uint32_t domain, std::uint32_t participant) const;
};

//! What the shared-memory transport's lock file of `port` in `dir` says of it.
enum class ShmPort {
  kUnused,             //!< no lock file: no reader has it (a segment without one is safe to take)
  kInUse,              //!< its reader lives (the lock is held)
  kLeftByADeadReader,  //!< the lock file stayed but nobody holds it: a killed reader's port
};

ShmPort shm_port_state(const std::filesystem::path& dir, std::uint32_t port);

//! The largest participant id whose ports stay inside one domain's range of the mapping.
std::uint32_t max_participant_id(const PortMapping& mapping);

//! The lowest participant id of `domain`, not in `taken`, whose two ports are kUnused in `dir`;
//! nullopt when there is none up to max_participant_id (the caller then leaves the choice to
//! Fast DDS). `taken`: the ids this process's participants have, of every domain (Fast DDS
//! refuses a second participant with one of them, whatever its domain).
std::optional<std::uint32_t> first_clear_id(const PortMapping& mapping, std::uint32_t domain,
                                            const std::set<std::uint32_t>& taken = {},
                                            const std::filesystem::path& dir = "/dev/shm");

}  // namespace duo::services::participant_id
