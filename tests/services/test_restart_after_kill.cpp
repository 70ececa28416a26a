// A process that takes the place of one killed in the middle of a message hears its peers.
//
// Fast DDS 2.9.1's shared-memory transport gives a new participant the port of the lowest free
// participant id, and a port whose reader was SIGKILLed counts as free: the newcomer deletes the
// dead port's segment and makes a new one under the same name. Its living peers keep writing
// into the deleted segment unless their health check noticed the death, and that check sees only
// a reader that died while waiting for data, not one that died while handling a message
// (upstream: eProsima/Fast-DDS#4728). So a bridge restarted by systemd after a crash could hear
// nothing of its controller, for ever. Our participants choose an id whose ports no killed
// process left behind (services/src/dds/participant_id.cpp).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "dds/participant_id.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {
using namespace std::chrono_literals;
using duo::test::Process;

std::string program(const std::string& name) { return std::string(DUO_TEST_BIN_DIR) + "/" + name; }

// Removes the shared-memory ports the killed readers left in `domain` (ours alone, by its
// lease), so that repeated runs do not use up its participant ids.
void remove_dead_ports(std::uint32_t domain) {
  namespace pid = duo::services::participant_id;
  const pid::PortMapping mapping;
  const std::filesystem::path shm = "/dev/shm";
  for (std::uint32_t id = 0; id <= pid::max_participant_id(mapping); ++id) {
    for (const std::uint32_t port :
         {mapping.discovery_port(domain, id), mapping.user_port(domain, id)}) {
      if (pid::shm_port_state(shm, port) != pid::ShmPort::kLeftByADeadReader) continue;
      const std::string segment = "fastrtps_port" + std::to_string(port);
      std::filesystem::remove(shm / segment);
      std::filesystem::remove(shm / (segment + "_el"));
    }
  }
}

TEST(RestartAfterKill, TheProcessAfterOneKilledMidMessageHearsTheWriter) {
  duo::test::DomainLease domain;
  const std::string d = std::to_string(domain.id());
  auto writer = std::make_unique<Process>(
      std::vector<std::string>{program("services_plan_writer"), "--domain", d, "--plan-id", "7",
                               "--points", "20", "--readers", "1"});
  // Each round: a reader that blocks in the plan's callback is killed there, and the next one
  // (which, without our choice of id, would take the dead one's ports) must get the plan.
  for (int round = 0; round < 3; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    Process stuck({program("services_plan_reader"), "--domain", d, "--name", "stuck", "--stuck"});
    ASSERT_TRUE(duo::test::wait_until(
        [&] { return stuck.out().find("stuck in plan 7") != std::string::npos; }, 20s))
        << stuck.out() << stuck.err() << writer->err();
    stuck.signal(SIGKILL);
    ASSERT_TRUE(stuck.wait(10s).has_value());

    Process fresh({program("services_plan_reader"), "--domain", d, "--name", "fresh"});
    EXPECT_TRUE(duo::test::wait_until(
        [&] { return fresh.out().find("\nplan 7 20 20") != std::string::npos; }, 20s))
        << fresh.out() << fresh.err();
  }
  writer->signal(SIGINT);
  EXPECT_TRUE(writer->wait(10s).has_value());
  remove_dead_ports(static_cast<std::uint32_t>(domain.id()));
}

}  // namespace
