#include "participant_id.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <string>

namespace duo::services::participant_id {

std::uint32_t PortMapping::discovery_port(std::uint32_t domain, std::uint32_t participant) const {
  return base + domain_gain * domain + offset_d1 + participant_gain * participant;
}

std::uint32_t PortMapping::user_port(std::uint32_t domain, std::uint32_t participant) const {
  return base + domain_gain * domain + offset_d3 + participant_gain * participant;
}

ShmPort shm_port_state(const std::filesystem::path& dir, std::uint32_t port) {
  const std::string lock = (dir / ("fastrtps_port" + std::to_string(port) + "_el")).string();
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return ShmPort::kUnused;
  // flock locks belong to an open file description, so even a participant of this very
  // process holds the lock against ours. Taken for a moment only, as Fast DDS's own test does.
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  return held ? ShmPort::kInUse : ShmPort::kLeftByADeadReader;
}

std::uint32_t max_participant_id(const PortMapping& mapping) {
  // Both ports of the id stay below the next domain's first one.
  const std::uint32_t top = std::max(mapping.offset_d1, mapping.offset_d3);
  if (mapping.participant_gain == 0 || mapping.domain_gain <= top) return 0;
  return (mapping.domain_gain - 1 - top) / mapping.participant_gain;
}

std::optional<std::uint32_t> first_clear_id(const PortMapping& mapping, std::uint32_t domain,
                                            const std::set<std::uint32_t>& taken,
                                            const std::filesystem::path& dir) {
  const std::uint32_t last = max_participant_id(mapping);
  for (std::uint32_t id = 0; id <= last; ++id) {
    if (!taken.contains(id) &&
        shm_port_state(dir, mapping.discovery_port(domain, id)) == ShmPort::kUnused &&
        shm_port_state(dir, mapping.user_port(domain, id)) == ShmPort::kUnused) {
      return id;
    }
  }
  return std::nullopt;
}

}  // namespace duo::services::participant_id
