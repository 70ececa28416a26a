// Two duo-controller processes and a fake duo over DDS on loopback (issue 7, "Tests with
// processes"): synchronised execution, stale pose, and a dead partner.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "duo/controller/agent_config.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using duo::services::QosProfile;
using duo::test::Process;
using duo::test::wait_until;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct TorqueSample {
  Clock::time_point received;
  double left{0}, right{0};
  double stamp{0};
};

//! What the test sees of one robot: its torque commands and its status.
struct RobotView {
  std::mutex mutex;
  std::vector<TorqueSample> torques;
  std::optional<duo_msgs::msg::ControllerStatus> status;
  std::vector<std::string> states_seen;

  std::size_t commands() {
    std::lock_guard lock(mutex);
    return torques.size();
  }
  std::string state() {
    std::lock_guard lock(mutex);
    return status ? status->state() : "";
  }
  std::string reason() {
    std::lock_guard lock(mutex);
    return status ? status->reason() : "";
  }
  bool saw(const std::string& s) {
    std::lock_guard lock(mutex);
    return std::find(states_seen.begin(), states_seen.end(), s) != states_seen.end();
  }
  //! The first zero command received at or after `t`, if any.
  std::optional<TorqueSample> first_zero_after(Clock::time_point t) {
    std::lock_guard lock(mutex);
    for (const auto& s : torques) {
      if (s.received >= t && s.left == 0.0 && s.right == 0.0) return s;
    }
    return std::nullopt;
  }
  std::optional<TorqueSample> first_nonzero() {
    std::lock_guard lock(mutex);
    for (const auto& s : torques) {
      if (s.left != 0.0 || s.right != 0.0) return s;
    }
    return std::nullopt;
  }
};

class ControllerProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = std::filesystem::temp_directory_path() /
              ("duo-controller-test-" + std::to_string(lease_.id()) + ".yaml");
    std::ofstream(config_) << "safety: {hold_time: 0.5}\n";
    node_ = std::make_unique<duo::services::Node>("controller_test", "/", lease_.id());
    plan_pub_ =
        node_->create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    for (const std::string name : {"left", "right"}) {
      RobotView* view = &views_[name];
      torque_subs_.push_back(node_->create_subscription<duo_msgs::msg::WheelTorque>(
          "/duo/" + name + "/wheel_torque", QosProfile::reliable(1),
          [view](const duo_msgs::msg::WheelTorque& m) {
            std::lock_guard lock(view->mutex);
            view->torques.push_back(
                {Clock::now(), m.left(), m.right(), duo::services::to_seconds(m.stamp())});
          }));
      status_subs_.push_back(node_->create_subscription<duo_msgs::msg::ControllerStatus>(
          "/duo/" + name + "/controller_status", QosProfile::reliable(1),
          [view](const duo_msgs::msg::ControllerStatus& m) {
            std::lock_guard lock(view->mutex);
            view->status = m;
            if (view->states_seen.empty() || view->states_seen.back() != m.state()) {
              view->states_seen.push_back(m.state());
            }
          }));
    }
  }
  void TearDown() override { std::filesystem::remove(config_); }

  std::unique_ptr<Process> start_agent(const std::string& robot) {
    return std::make_unique<Process>(
        std::vector<std::string>{duo::test::bin("duo-controller"), "--robot", robot, "--domain",
                                 std::to_string(lease_.id()), "--config", config_.string()});
  }
  std::unique_ptr<Process> start_fake_duo(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{std::string(DUO_TEST_BIN_DIR) + "/duo-fake-duo", "--domain",
                                  std::to_string(lease_.id())};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<Process>(argv);
  }
  //! Everyone up: both agents' statuses seen and the plan matched by both agents and the fake.
  void wait_for_everyone() {
    ASSERT_TRUE(wait_until([&] { return !views_["left"].state().empty(); }, 15s));
    ASSERT_TRUE(wait_until([&] { return !views_["right"].state().empty(); }, 15s));
    ASSERT_TRUE(plan_pub_->wait_for_subscribers(3, 15s));
  }

  //! A smooth straight run of `length` metres in `duration` seconds, side by side.
  duo_msgs::msg::DuoPlan plan(std::uint32_t id, double start_in, double duration, double length) {
    duo_msgs::msg::DuoPlan p;
    p.plan_id(id);
    p.left_robot("left");
    p.right_robot("right");
    p.step_time(0.2);
    p.net_length(0.8);
    start_wall_ = duo::services::to_seconds(duo::services::now_stamp()) + start_in;
    p.start_time() = duo::services::stamp_from_seconds(start_wall_);
    const int n = static_cast<int>(std::round(duration / 0.2));
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n, smooth = s * s * (3 - 2 * s);
      duo_msgs::msg::TrajectoryPoint l, r;
      l.t(0.2 * i);
      l.x(0.5 + length * smooth);
      l.y(1.0);
      r = l;
      r.y(1.6);
      p.left().push_back(l);
      p.right().push_back(r);
    }
    return p;
  }
  void expect_neither_robot_drove() {
    EXPECT_FALSE(views_["left"].first_nonzero().has_value()) << "the left robot drove";
    EXPECT_FALSE(views_["right"].first_nonzero().has_value()) << "the right robot drove";
  }
  void expect_exits_cleanly(Process& p) {
    p.signal(SIGINT);
    const auto code = p.wait(10s);
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, 0) << p.err();
  }

  duo::test::DomainLease lease_;
  std::filesystem::path config_;
  std::unique_ptr<duo::services::Node> node_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::DuoPlan>> plan_pub_;
  std::map<std::string, RobotView> views_;
  std::vector<std::shared_ptr<duo::services::Subscription<duo_msgs::msg::WheelTorque>>>
      torque_subs_;
  std::vector<std::shared_ptr<duo::services::Subscription<duo_msgs::msg::ControllerStatus>>>
      status_subs_;
  double start_wall_{0};
};

TEST_F(ControllerProcessTest, BothAgentsExecuteOnePlanInSync) {
  auto fake = start_fake_duo();
  auto left = start_agent("left");
  auto right = start_agent("right");
  wait_for_everyone();
  ASSERT_TRUE(plan_pub_->publish(plan(1, 1.5, 3.0, 0.5)));
  ASSERT_TRUE(wait_until(
      [&] { return views_["left"].state() == "done" && views_["right"].state() == "done"; }, 20s))
      << "left: " << views_["left"].state() << " " << views_["left"].reason()
      << "; right: " << views_["right"].state() << " " << views_["right"].reason();
  for (const std::string name : {"left", "right"}) {
    RobotView& v = views_[name];
    EXPECT_TRUE(v.saw("tracking")) << name;
    std::lock_guard lock(v.mutex);
    EXPECT_LT(v.status->tracking_error_max(), 0.02) << name;
    EXPECT_EQ(v.status->plan_id(), 1u);
  }
  // In sync: both began driving at the plan's start time, within a couple of cycles.
  const auto l = views_["left"].first_nonzero(), r = views_["right"].first_nonzero();
  ASSERT_TRUE(l && r);
  EXPECT_NEAR(l->stamp, start_wall_, 0.03);
  EXPECT_NEAR(r->stamp, start_wall_, 0.03);
  EXPECT_NEAR(l->stamp, r->stamp, 0.03);
  expect_exits_cleanly(*left);
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

// The pose publisher is a process of its own (as the simulator or SLAM is; it reads no
// wheel_torque), relaying the fake duo's ground truth.
TEST_F(ControllerProcessTest, LosingThePoseStopsBothWithin150ms) {
  auto fake = start_fake_duo({"--pose-topic", "true_pose"});
  auto localiser = start_fake_duo({"--relay"});
  auto left = start_agent("left");
  auto right = start_agent("right");
  wait_for_everyone();
  ASSERT_TRUE(plan_pub_->publish(plan(2, 1.5, 10.0, 1.5)));
  ASSERT_TRUE(wait_until(
      [&] { return views_["left"].state() == "tracking" && views_["right"].state() == "tracking"; },
      10s));
  ASSERT_TRUE(wait_until(
      [&] { return duo::services::to_seconds(duo::services::now_stamp()) > start_wall_ + 1.0; },
      5s));
  const auto killed = Clock::now();
  localiser->signal(SIGKILL);
  for (const std::string name : {"left", "right"}) {
    RobotView& v = views_[name];
    ASSERT_TRUE(wait_until([&] { return v.first_zero_after(killed).has_value(); }, 2s))
        << name << " (" << v.state() << ": " << v.reason() << ", " << v.commands()
        << " commands)\nleft agent:\n"
        << left->err() << "\nright agent:\n"
        << right->err();
    const auto ms =
        std::chrono::duration<double, std::milli>(v.first_zero_after(killed)->received - killed)
            .count();
    RecordProperty(name + "_stop_ms", std::to_string(ms));
    EXPECT_LT(ms, 150.0) << name;
    ASSERT_TRUE(wait_until([&] { return v.state() == "stopped"; }, 1s)) << name;
    EXPECT_NE(v.reason().find("stale pose"), std::string::npos) << name << ": " << v.reason();
  }
  expect_exits_cleanly(*left);
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

TEST_F(ControllerProcessTest, KillingOneAgentStopsTheOtherWithin400ms) {
  auto fake = start_fake_duo();
  auto left = start_agent("left");
  auto right = start_agent("right");
  wait_for_everyone();
  ASSERT_TRUE(plan_pub_->publish(plan(3, 1.5, 10.0, 1.5)));
  ASSERT_TRUE(wait_until(
      [&] { return views_["left"].state() == "tracking" && views_["right"].state() == "tracking"; },
      10s));
  ASSERT_TRUE(wait_until(
      [&] { return duo::services::to_seconds(duo::services::now_stamp()) > start_wall_ + 1.0; },
      5s));
  const auto killed = Clock::now();
  left->signal(SIGKILL);
  RobotView& v = views_["right"];
  ASSERT_TRUE(wait_until([&] { return v.first_zero_after(killed).has_value(); }, 2s));
  const auto ms =
      std::chrono::duration<double, std::milli>(v.first_zero_after(killed)->received - killed)
          .count();
  RecordProperty("right_stop_ms", std::to_string(ms));
  EXPECT_LT(ms, 400.0);
  ASSERT_TRUE(wait_until([&] { return v.state() == "stopped"; }, 1s));
  EXPECT_NE(v.reason().find("partner left silent"), std::string::npos) << v.reason();
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

// The start handshake over DDS (issue 13): every way one agent can miss the plan ends with
// neither robot driving, and the other agent saying why.
TEST_F(ControllerProcessTest, APlanTheRightRefusesDrivesNeitherRobot) {
  auto fake = start_fake_duo();
  auto left = start_agent("left");
  auto right = start_agent("right");
  wait_for_everyone();
  auto bad = plan(11, 1.5, 3.0, 0.5);
  bad.right()[3].y(std::nan(""));
  ASSERT_TRUE(plan_pub_->publish(bad));
  ASSERT_TRUE(wait_until([&] { return views_["left"].state() == "stopped"; }, 10s))
      << views_["left"].state() << ": " << views_["left"].reason();
  EXPECT_NE(views_["left"].reason().find("plan 11 not started: partner right has not accepted it"),
            std::string::npos)
      << views_["left"].reason();
  EXPECT_NE(views_["right"].reason().find("plan 11 refused"), std::string::npos)
      << views_["right"].reason();
  expect_neither_robot_drove();
  EXPECT_FALSE(views_["left"].saw("tracking"));
  expect_exits_cleanly(*left);
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

// The right agent starts after the plan's only writer has gone: the latched sample went with
// it, so the right never receives the plan the left is waiting on.
TEST_F(ControllerProcessTest, APlanOnlyTheLeftReceivedDrivesNeitherRobot) {
  auto fake = start_fake_duo();
  auto left = start_agent("left");
  ASSERT_TRUE(wait_until([&] { return !views_["left"].state().empty(); }, 15s));
  {
    duo::services::Node writer("one_shot_planner", "/", lease_.id());
    auto pub = writer.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    ASSERT_TRUE(pub->wait_for_subscribers(1, 15s));
    ASSERT_TRUE(pub->publish(plan(12, 6.0, 3.0, 0.5)));
    ASSERT_TRUE(wait_until([&] { return views_["left"].state() == "waiting"; }, 5s));
  }
  auto right = start_agent("right");
  ASSERT_TRUE(wait_until([&] { return views_["left"].state() == "stopped"; }, 20s))
      << views_["left"].state() << ": " << views_["left"].reason();
  EXPECT_NE(views_["left"].reason().find("plan 12 not started: partner right"), std::string::npos)
      << views_["left"].reason();
  EXPECT_EQ(views_["right"].state(), "idle") << views_["right"].reason();
  expect_neither_robot_drove();
  expect_exits_cleanly(*left);
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

// The right agent joins after the start: it receives the latched plan late and refuses it.
TEST_F(ControllerProcessTest, APlanTheRightReceivesAfterItsStartDrivesNeitherRobot) {
  auto fake = start_fake_duo();
  auto left = start_agent("left");
  ASSERT_TRUE(wait_until([&] { return !views_["left"].state().empty(); }, 15s));
  ASSERT_TRUE(plan_pub_->wait_for_subscribers(2, 15s));  // the left agent and the fake duo
  ASSERT_TRUE(plan_pub_->publish(plan(13, 1.0, 3.0, 0.5)));
  ASSERT_TRUE(wait_until([&] { return views_["left"].state() == "stopped"; }, 10s))
      << views_["left"].state() << ": " << views_["left"].reason();
  auto right = start_agent("right");
  ASSERT_TRUE(wait_until(
      [&] { return views_["right"].reason().find("plan 13 refused") != std::string::npos; }, 15s))
      << views_["right"].state() << ": " << views_["right"].reason();
  EXPECT_NE(views_["right"].reason().find("past"), std::string::npos) << views_["right"].reason();
  expect_neither_robot_drove();
  expect_exits_cleanly(*left);
  expect_exits_cleanly(*right);
  expect_exits_cleanly(*fake);
}

TEST_F(ControllerProcessTest, RefusesAPlanThatStartedOrIsForOtherRobots) {
  auto left = start_agent("left");
  ASSERT_TRUE(wait_until([&] { return !views_["left"].state().empty(); }, 15s));
  ASSERT_TRUE(plan_pub_->wait_for_subscribers(1, 15s));
  auto late = plan(4, -2.0, 3.0, 0.5);
  ASSERT_TRUE(plan_pub_->publish(late));
  ASSERT_TRUE(
      wait_until([&] { return views_["left"].reason().find("refused") != std::string::npos; }, 5s));
  EXPECT_NE(views_["left"].reason().find("past"), std::string::npos) << views_["left"].reason();
  EXPECT_EQ(views_["left"].state(), "idle");
  auto other = plan(5, 5.0, 3.0, 0.5);
  other.left_robot("alpha");
  other.right_robot("beta");
  ASSERT_TRUE(plan_pub_->publish(other));
  ASSERT_TRUE(wait_until(
      [&] { return views_["left"].reason().find("plan 5 refused") != std::string::npos; }, 5s));
  EXPECT_NE(views_["left"].reason().find("alpha"), std::string::npos);
  expect_exits_cleanly(*left);
}

TEST_F(ControllerProcessTest, BadUsageExitsWithCode2) {
  const auto r = duo::test::run(
      {duo::test::bin("duo-controller"), "--robot", "left", "--controller", "pid"}, 10s);
  EXPECT_EQ(r.exit_code, 2);
  const auto missing = duo::test::run({duo::test::bin("duo-controller")}, 10s);
  EXPECT_EQ(missing.exit_code, 2);
  std::ofstream(config_) << "mrac: {gama_x: [1, 1]}\n";
  const auto bad = duo::test::run({duo::test::bin("duo-controller"), "--robot", "left", "--config",
                                   config_.string(), "--domain", std::to_string(lease_.id())},
                                  10s);
  EXPECT_EQ(bad.exit_code, 2);
  // Exactly one line: the file, the key path, what is wrong and a suggestion.
  EXPECT_EQ(bad.err, "error: " + config_.string() +
                         ": mrac.gama_x: unknown key (did you mean 'gamma_x'?)\n");
  std::ofstream(config_) << "controller: {rate_hz: 5}\n";
  const auto range =
      duo::test::run({duo::test::bin("duo-controller"), "--robot", "left", "--config",
                      config_.string(), "--domain", std::to_string(lease_.id())},
                     10s);
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_EQ(range.err, "error: " + config_.string() +
                           ": controller.rate_hz: must be in [10, 1000] Hz, got 5\n");
}

TEST_F(ControllerProcessTest, PrintConfigShowsTheEffectiveConfigAndRobotAndReadsBack) {
  std::ofstream(config_) << "controller: {kind: model}\nsafety: {hold_time: 0.5}\n";
  const auto robot = config_.string() + ".robot.yaml";
  std::ofstream(robot) << "robot: {mass: 1.7}\n";
  const auto r = duo::test::run(
      {duo::test::bin("duo-controller"), "--config", config_.string(), "--robot-description", robot,
       "--print-config", "--domain", std::to_string(lease_.id())},
      10s);
  std::filesystem::remove(robot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kind: model"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hold_time: 0.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mass: 1.7"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wheel_separation: 0.287"), std::string::npos) << r.out;
  // Both parts read back: the controller's sections as a controller config, `robot:` as a
  // robot description.
  const std::string out = r.out;
  const auto robot_at = out.find("\nrobot:\n");
  ASSERT_NE(robot_at, std::string::npos) << out;
  const auto cfg =
      duo::config::read_text<duo::controller::AgentConfig>(out.substr(0, robot_at), "printed");
  EXPECT_EQ(cfg.controller.kind, duo::controller::ControllerKind::kModel);
  EXPECT_EQ(cfg.safety.hold_time, 0.5);
  const auto desc =
      duo::config::read_text<duo::RobotDescription>(out.substr(robot_at), "printed", "robot");
  EXPECT_EQ(desc.mass, 1.7);
}

}  // namespace
