// The choice of a participant id clear of ports a killed process left (participant_id.hpp),
// on a scratch directory standing in for /dev/shm: a held lock file is a living reader's port,
// an unheld one a killed reader's, none an unused port.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dds/participant_id.hpp"

namespace {
namespace fs = std::filesystem;
namespace pid = duo::services::participant_id;

class ShmDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("duo-participant-id-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (int fd : held_) ::close(fd);
    fs::remove_all(dir_);
  }

  fs::path lock_file(std::uint32_t port) const {
    return dir_ / ("fastrtps_port" + std::to_string(port) + "_el");
  }
  //! A port whose reader lives: its lock file, locked by us.
  void reader_lives_on(std::uint32_t port) {
    std::ofstream(lock_file(port)).close();
    const int fd = ::open(lock_file(port).c_str(), O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    held_.push_back(fd);
  }
  //! A port whose reader was killed: the lock file stayed, nobody holds it.
  void reader_killed_on(std::uint32_t port) { std::ofstream(lock_file(port)).close(); }
  //! Both of participant `id`'s ports of `domain` (the default mapping).
  std::vector<std::uint32_t> ports_of(std::uint32_t domain, std::uint32_t id) const {
    return {mapping_.discovery_port(domain, id), mapping_.user_port(domain, id)};
  }

  fs::path dir_;
  pid::PortMapping mapping_;
  std::vector<int> held_;
};

TEST(PortMapping, IsTheRtpsDefaultOne) {
  const pid::PortMapping m;
  EXPECT_EQ(m.discovery_port(0, 0), 7410u);
  EXPECT_EQ(m.user_port(0, 0), 7411u);
  EXPECT_EQ(m.discovery_port(1, 2), 7664u);
  EXPECT_EQ(m.user_port(232, 119), 7400u + 250u * 232u + 11u + 238u);
  // The last id's user port stays below the next domain's first port.
  EXPECT_EQ(pid::max_participant_id(m), 119u);
  EXPECT_LT(m.user_port(5, pid::max_participant_id(m)), m.base + m.domain_gain * 6);
}

TEST_F(ShmDir, TellsUnusedLivingAndDeadPortsApart) {
  reader_lives_on(7411);
  reader_killed_on(7413);
  EXPECT_EQ(pid::shm_port_state(dir_, 7411), pid::ShmPort::kInUse);
  EXPECT_EQ(pid::shm_port_state(dir_, 7413), pid::ShmPort::kLeftByADeadReader);
  EXPECT_EQ(pid::shm_port_state(dir_, 7415), pid::ShmPort::kUnused);
  // Looking does not take the lock away, nor leave one on the dead port.
  EXPECT_EQ(pid::shm_port_state(dir_, 7411), pid::ShmPort::kInUse);
  EXPECT_EQ(pid::shm_port_state(dir_, 7413), pid::ShmPort::kLeftByADeadReader);
}

TEST_F(ShmDir, AnEmptyMachineGivesIdZero) {
  EXPECT_EQ(pid::first_clear_id(mapping_, 0, {}, dir_), 0u);
  EXPECT_EQ(pid::first_clear_id(mapping_, 42, {}, dir_), 0u);
}

TEST_F(ShmDir, SkipsLivingReadersAndTheDeadOnesPorts) {
  const std::uint32_t domain = 7;
  for (auto port : ports_of(domain, 0)) reader_lives_on(port);
  for (auto port : ports_of(domain, 1)) reader_killed_on(port);
  reader_killed_on(ports_of(domain, 2)[1]);  // a dead user port alone is enough to skip 2
  EXPECT_EQ(pid::first_clear_id(mapping_, domain, {}, dir_), 3u);
  // Another domain's ports are not this one's.
  EXPECT_EQ(pid::first_clear_id(mapping_, domain + 1, {}, dir_), 0u);
}

TEST_F(ShmDir, SkipsTheIdsThisProcessHasOnAnyDomain) {
  // Fast DDS keeps one set of ids per process, whatever the domain.
  EXPECT_EQ(pid::first_clear_id(mapping_, 9, {0, 1, 3}, dir_), 2u);
  for (auto port : ports_of(9, 2)) reader_killed_on(port);
  EXPECT_EQ(pid::first_clear_id(mapping_, 9, {0, 1, 3}, dir_), 4u);
}

TEST_F(ShmDir, ASegmentWithoutLockFileIsFreeToTake) {
  // What a reader that closed cleanly leaves while its writers still map the segment: whoever
  // opens it next gets the writers' data, so it is not a reason to skip the id.
  std::ofstream(dir_ / "fastrtps_port7410").close();
  std::ofstream(dir_ / "fastrtps_port7411").close();
  EXPECT_EQ(pid::first_clear_id(mapping_, 0, {}, dir_), 0u);
}

TEST_F(ShmDir, NoClearIdLeavesTheChoiceToFastDds) {
  for (std::uint32_t id = 0; id <= pid::max_participant_id(mapping_); ++id) {
    reader_killed_on(mapping_.discovery_port(3, id));
  }
  EXPECT_EQ(pid::first_clear_id(mapping_, 3, {}, dir_), std::nullopt);
}

TEST_F(ShmDir, FollowsAProfilesOwnPortMapping) {
  pid::PortMapping m;
  m.base = 9000;
  m.participant_gain = 4;
  for (auto port : {m.discovery_port(0, 0), m.user_port(0, 0)}) reader_lives_on(port);
  EXPECT_EQ(pid::first_clear_id(m, 0, {}, dir_), 1u);
  EXPECT_EQ(pid::max_participant_id(m), 59u);
}

}  // namespace
