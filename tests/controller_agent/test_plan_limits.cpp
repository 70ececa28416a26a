// A plan too large for the type's bound cannot swell a controller (issue 13, "Plans that go
// missing or swell"): two real duo-controller processes get a plan of a million points per
// robot (64 MB) from a writer built with an unbounded copy of DuoPlan (same DDS type name, as
// any participant could be). Their plan readers keep fixed payloads of the bounded type's size
// (DuoPlan: 100 000 points per robot, 6.4 MB) and drop the sample at its first fragment:
// nothing is reassembled, nothing deserialised. Before, the same plan took each controller
// from 22 MB to a peak of 444 MB (VmHWM), 382 MB after, and was even accepted.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using duo::services::QosProfile;
using duo::test::Process;
using duo::test::wait_until;
using namespace std::chrono_literals;

//! A field of /proc/PID/status in kB ("VmRSS", "VmHWM"); -1 when absent.
long status_kb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

// What a controller may add to its peak while refusing the plan: its reader's fixed payload
// (6.4 MB, calloc'ed when the reader was made and untouched until a plan fills it) were it all
// touched, the writer's shared-memory segment it reads fragments from (512 kB), and allocator
// noise. The plan itself, reassembled and deserialised, would be 64 MB and more (444 MB before).
constexpr long kPeakGrowthBoundKb = 16 * 1024;

class ControllerPlanLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = std::filesystem::temp_directory_path() /
              ("duo-plan-limits-" + std::to_string(lease_.id()) + ".yaml");
    std::ofstream(config_) << "safety: {hold_time: 0.5}\n";
    node_ = std::make_unique<duo::services::Node>("plan_limits_test", "/", lease_.id());
    plan_pub_ =
        node_->create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    for (const std::string robot : {"left", "right"}) {
      status_subs_.push_back(node_->create_subscription<duo_msgs::msg::ControllerStatus>(
          "/duo/" + robot + "/controller_status", QosProfile::reliable(1),
          [this, robot](const duo_msgs::msg::ControllerStatus& m) {
            std::lock_guard lock(mutex_);
            plan_ids_[robot].insert(m.plan_id());
            reasons_[robot] += m.reason() + "\n";
          }));
    }
  }
  void TearDown() override { std::filesystem::remove(config_); }

  std::unique_ptr<Process> start_agent(const std::string& robot) {
    return std::make_unique<Process>(
        std::vector<std::string>{duo::test::bin("duo-controller"), "--robot", robot, "--domain",
                                 std::to_string(lease_.id()), "--config", config_.string()});
  }
  bool reported(const std::string& robot) {
    std::lock_guard lock(mutex_);
    return !plan_ids_[robot].empty();
  }
  //! The agent took plan `id` (accepted or refused it, either way it read it).
  bool read_plan(const std::string& robot, const Process& agent, std::uint32_t id) {
    const std::string named = "plan " + std::to_string(id);
    std::lock_guard lock(mutex_);
    return plan_ids_[robot].count(id) > 0 ||
           reasons_[robot].find(named + " ") != std::string::npos ||
           agent.err().find(named + " ") != std::string::npos;
  }

  duo_msgs::msg::DuoPlan normal_plan(std::uint32_t id) {
    duo_msgs::msg::DuoPlan p;
    p.plan_id(id);
    p.left_robot("left");
    p.right_robot("right");
    p.step_time(0.2);
    p.net_length(0.8);
    p.start_time() = duo::services::stamp_from_seconds(
        duo::services::to_seconds(duo::services::now_stamp()) + 5.0);
    for (int i = 0; i <= 20; ++i) {
      duo_msgs::msg::TrajectoryPoint l;
      l.t(0.2 * i);
      l.x(0.5 + 0.01 * i);
      l.y(1.0);
      auto r = l;
      r.y(1.6);
      p.left().push_back(l);
      p.right().push_back(r);
    }
    return p;
  }

  duo::test::DomainLease lease_;
  std::filesystem::path config_;
  std::unique_ptr<duo::services::Node> node_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::DuoPlan>> plan_pub_;
  std::vector<std::shared_ptr<duo::services::Subscription<duo_msgs::msg::ControllerStatus>>>
      status_subs_;
  std::mutex mutex_;
  std::map<std::string, std::set<std::uint32_t>> plan_ids_;
  std::map<std::string, std::string> reasons_;
};

TEST_F(ControllerPlanLimits, AMillionPointPlanIsDroppedUnreadLoggedAndANormalPlanStillArrives) {
  auto left = start_agent("left");
  auto right = start_agent("right");
  ASSERT_TRUE(wait_until([&] { return reported("left") && reported("right"); }, 20s))
      << left->err() << right->err();
  ASSERT_TRUE(plan_pub_->wait_for_subscribers(2, 15s));
  const long left_before = status_kb(left->pid(), "VmRSS");
  const long right_before = status_kb(right->pid(), "VmRSS");
  ASSERT_GT(left_before, 0);
  ASSERT_GT(right_before, 0);

  Process writer({std::string(DUO_TEST_BIN_DIR) + "/services_unbounded_plan_writer", "--domain",
                  std::to_string(lease_.id()), "--points", "1000000", "--readers", "2", "--plan-id",
                  "7", "--start-in", "30"});
  ASSERT_TRUE(
      wait_until([&] { return writer.out().find("published 7") != std::string::npos; }, 60s))
      << writer.err();
  // Each agent logs the drop once, naming the topic.
  for (auto* agent : {left.get(), right.get()}) {
    ASSERT_TRUE(wait_until(
        [&] { return agent->err().find("dropped a sample of") != std::string::npos; }, 20s))
        << agent->err();
    const std::string err = agent->err();
    const auto at = err.find("dropped a sample of");
    EXPECT_NE(err.find("rt/duo/plan", at), std::string::npos) << err;
    EXPECT_EQ(err.find("dropped a sample of", at + 1), std::string::npos) << "logged twice:\n"
                                                                          << err;
  }
  // And neither read it: no status, log or reason names plan 7.
  EXPECT_FALSE(read_plan("left", *left, 7)) << left->err();
  EXPECT_FALSE(read_plan("right", *right, 7)) << right->err();

  const long left_peak = status_kb(left->pid(), "VmHWM");
  const long right_peak = status_kb(right->pid(), "VmHWM");
  RecordProperty("left_rss_before_kb", std::to_string(left_before));
  RecordProperty("left_peak_kb", std::to_string(left_peak));
  RecordProperty("right_rss_before_kb", std::to_string(right_before));
  RecordProperty("right_peak_kb", std::to_string(right_peak));
  EXPECT_LE(left_peak, left_before + kPeakGrowthBoundKb);
  EXPECT_LE(right_peak, right_before + kPeakGrowthBoundKb);

  // The hostile writer still there, a normal plan reaches both.
  ASSERT_TRUE(plan_pub_->publish(normal_plan(8)));
  EXPECT_TRUE(wait_until([&] { return read_plan("left", *left, 8); }, 10s)) << left->err();
  EXPECT_TRUE(wait_until([&] { return read_plan("right", *right, 8); }, 10s)) << right->err();

  writer.signal(SIGTERM);
  EXPECT_EQ(writer.wait(10s), std::optional<int>(0)) << writer.err();
  for (auto* agent : {left.get(), right.get()}) {
    agent->signal(SIGINT);
    EXPECT_EQ(agent->wait(10s), std::optional<int>(0)) << agent->err();
  }
}

// Within the payload size, a sequence may still claim more points than its bound: 100 001 for
// the left robot and none for the right is 3.2 MB. It must not deserialise (fastcdr would
// resize to any count the bytes allow: cmake/RunFastddsgen.cmake checks the bound first).
TEST_F(ControllerPlanLimits, ASequenceOverItsBoundWithinThePayloadIsDroppedAndLogged) {
  auto left = start_agent("left");
  ASSERT_TRUE(wait_until([&] { return reported("left"); }, 20s)) << left->err();
  Process writer({std::string(DUO_TEST_BIN_DIR) + "/services_unbounded_plan_writer", "--domain",
                  std::to_string(lease_.id()), "--points", "100001", "--right-points", "0",
                  "--readers", "1", "--plan-id", "9", "--start-in", "30"});
  ASSERT_TRUE(
      wait_until([&] { return writer.out().find("published 9") != std::string::npos; }, 30s))
      << writer.err();
  ASSERT_TRUE(wait_until(
      [&] { return left->err().find("that do not deserialise") != std::string::npos; }, 20s))
      << left->err();
  EXPECT_NE(left->err().find("rt/duo/plan"), std::string::npos) << left->err();
  EXPECT_FALSE(read_plan("left", *left, 9)) << left->err();
  ASSERT_TRUE(plan_pub_->publish(normal_plan(10)));
  EXPECT_TRUE(wait_until([&] { return read_plan("left", *left, 10); }, 10s)) << left->err();
  writer.signal(SIGTERM);
  EXPECT_EQ(writer.wait(10s), std::optional<int>(0)) << writer.err();
  left->signal(SIGINT);
  EXPECT_EQ(left->wait(10s), std::optional<int>(0)) << left->err();
}

}  // namespace
