// The whole localisation path as on the robots, on the simulator: the emulated LDS-01s on their
// ptys, the real duo-bridge (odometry) and duo-localizer per robot, over DDS. The localiser's
// pose is compared with the simulator's ground truth (/duo/sim/<robot>/pose) while the left
// robot drives; then the simulator's reset carries the robot back to its start (its wheels'
// odometry does not see it): the localiser must call it lost and stop the pose.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <vector>

#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using duo::test::bin;
using duo::test::Process;
using duo::test::wait_until;

// A room with two boxes (so no two places look alike), the left robot's way ahead clear for
// 1.5 m, the right robot far enough that a 2.5 m net stays slack.
constexpr const char* kScenario = R"(name: localizer-on-sim
map:
  resolution: 0.05
  size: [6.0, 4.0]
  obstacles:
    - {center: [4.6, 3.2], size: [0.4, 0.6]}
    - {center: [2.5, 0.3], size: [1.0, 0.3]}
objects:
  - {position: [5.0, 0.8]}
start:
  left:  [1.0, 2.6, 0.0]
  right: [1.0, 1.2, 0.0]
goal:
  left:  [4.0, 2.6, 0.0]
  right: [4.0, 1.2, 0.0]
robot: {radius: 0.21}
net: {length: 2.5}
)";

struct Stamped {
  double t, x, y, phi;
};

double yaw(const geometry_msgs::msg::PoseStamped& m) {
  const auto& q = m.pose().orientation();
  return 2 * std::atan2(q.z(), q.w());
}

//! The truth at instant t, interpolated; nullopt outside what was received.
std::optional<Stamped> truth_at(const std::vector<Stamped>& truth, double t) {
  for (std::size_t i = 1; i < truth.size(); ++i) {
    if (truth[i - 1].t <= t && t <= truth[i].t) {
      const double u = (t - truth[i - 1].t) / std::max(1e-9, truth[i].t - truth[i - 1].t);
      const auto& a = truth[i - 1];
      const auto& b = truth[i];
      return Stamped{t, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.phi + u * (b.phi - a.phi)};
    }
  }
  return std::nullopt;
}

class LocalizerOnSimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* program : {"duo-sim", "duo-bridge", "duo-localizer", "duo"}) {
      if (!fs::exists(bin(program))) GTEST_SKIP() << bin(program) << " is not built";
    }
    dir_ = fs::temp_directory_path() / ("duo-localizer-on-sim-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scenario.yaml") << kScenario;
    node_ = std::make_unique<duo::services::Node>("localizer_on_sim_test", "/duo", domain_.id());
    const auto keep = [this](std::vector<Stamped>& into) {
      return [this, &into](const geometry_msgs::msg::PoseStamped& m) {
        std::lock_guard lock(mutex_);
        into.push_back({duo::services::to_seconds(m.header().stamp()), m.pose().position().x(),
                        m.pose().position().y(), yaw(m)});
      };
    };
    subs_.push_back(node_->create_subscription<geometry_msgs::msg::PoseStamped>(
        "/duo/left/pose", duo::services::QosProfile::sensor(), keep(poses_)));
    subs_.push_back(node_->create_subscription<geometry_msgs::msg::PoseStamped>(
        "/duo/sim/left/pose", duo::services::QosProfile::sensor(), keep(truth_)));
    subs_.push_back(node_->create_subscription<duo_msgs::msg::LocalizerStatus>(
        "/duo/left/localizer_status", duo::services::QosProfile::reliable(1),
        [this](const duo_msgs::msg::LocalizerStatus& m) {
          std::lock_guard lock(mutex_);
          state_ = m.state();
          reason_ = m.reason();
        }));
    torque_ = node_->create_publisher<duo_msgs::msg::WheelTorque>(
        "/duo/left/wheel_torque", duo::services::QosProfile::reliable());
  }

  std::vector<std::string> with_domain(std::vector<std::string> argv) const {
    argv.insert(argv.end(), {"--domain", std::to_string(domain_.id())});
    return argv;
  }

  void start_stack() {
    sim_ =
        std::make_unique<Process>(with_domain({bin("duo-sim"), (dir_ / "scenario.yaml").string(),
                                               "--pty-dir", (dir_ / "pty").string(), "--no-pose"}));
    ASSERT_TRUE(wait_until([&] { return sim_->out().find("ready") != std::string::npos; }, 20s))
        << sim_->err();
    for (const std::string robot : {"left", "right"}) {
      bridges_.push_back(std::make_unique<Process>(with_domain(
          {bin("duo-bridge"), "--robot", robot, "--port", (dir_ / "pty" / robot).string()})));
      localizers_.push_back(std::make_unique<Process>(
          with_domain({bin("duo-localizer"), "--robot", robot, "--port",
                       (dir_ / "pty" / (robot + "-lidar")).string(), "--scenario",
                       (dir_ / "scenario.yaml").string()})));
    }
  }

  std::string logs() const {
    return "\nlocalizer-left:\n" + localizers_.at(0)->err() + "\nbridge-left:\n" +
           bridges_.at(0)->err() + "\nsim:\n" + sim_->err();
  }

  void TearDown() override {
    for (auto* group : {&localizers_, &bridges_}) {
      for (auto& p : *group) p->signal(SIGTERM);
      for (auto& p : *group) p->wait(10s);
    }
    if (sim_) {
      sim_->signal(SIGTERM);
      sim_->wait(10s);
    }
    subs_.clear();
    fs::remove_all(dir_);
  }

  duo::test::DomainLease domain_;
  fs::path dir_;
  std::unique_ptr<duo::services::Node> node_;
  std::vector<std::shared_ptr<void>> subs_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::WheelTorque>> torque_;
  std::unique_ptr<Process> sim_;
  std::vector<std::unique_ptr<Process>> bridges_, localizers_;
  std::mutex mutex_;
  std::vector<Stamped> poses_, truth_;
  std::string state_, reason_;
};

TEST_F(LocalizerOnSimTest, TracksADrivingRobotAndStopsThePoseWhenItIsCarriedAway) {
  start_stack();
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard lock(mutex_);
        return state_ == "tracking" && !poses_.empty();
      },
      30s))
      << "state " << state_ << ": " << reason_ << logs();

  // Drive the left robot forward about 1 m.
  std::uint32_t seq = 0;
  double start_x = 0;
  {
    std::lock_guard lock(mutex_);
    start_x = truth_.empty() ? 1.0 : truth_.back().x;
  }
  const bool drove = wait_until(
      [&] {
        duo_msgs::msg::WheelTorque cmd;
        cmd.stamp() = duo::services::now_stamp();
        cmd.left(0.025);
        cmd.right(0.025);
        cmd.seq(++seq);
        torque_->publish(cmd);
        std::lock_guard lock(mutex_);
        return !truth_.empty() && truth_.back().x > start_x + 1.0;
      },
      30s, 10ms);
  ASSERT_TRUE(drove) << logs();
  // The bridge's command timeout zeroes the wheels once the commands stop.

  // Every localiser pose while driving against the truth at its own stamp.
  double sum_sq = 0, worst = 0, worst_heading = 0;
  int compared = 0;
  {
    std::lock_guard lock(mutex_);
    for (const auto& p : poses_) {
      const auto t = truth_at(truth_, p.t);
      if (!t) continue;
      const double d = std::hypot(p.x - t->x, p.y - t->y);
      sum_sq += d * d;
      worst = std::max(worst, d);
      worst_heading =
          std::max(worst_heading, std::abs(std::remainder(p.phi - t->phi, 2 * std::numbers::pi)));
      ++compared;
    }
  }
  ASSERT_GT(compared, 100) << logs();  // a second of poses at least
  const double rms = std::sqrt(sum_sq / compared);
  RecordProperty("position_rms_m", std::to_string(rms));
  RecordProperty("position_max_m", std::to_string(worst));
  EXPECT_LT(rms, 0.02) << compared << " poses";
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(worst_heading, 0.05);

  // Kidnapped: the simulator puts the robot back 1 m behind, the wheels' odometry unaware.
  const bool reset = wait_until(
      [&] {
        return duo::test::run(with_domain({bin("duo"), "sim", "reset"}), 10s).exit_code == 0;
      },
      20s, 200ms);
  ASSERT_TRUE(reset) << logs();
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard lock(mutex_);
        return state_ == "lost";
      },
      10s))
      << "state " << state_ << logs();
  const double lost_at = duo::services::wall_seconds();
  // Lost either way: matches too poor for a second, or a good one where the odometry cannot
  // have gone (then it may come back at the true place after three agreeing matches).
  EXPECT_TRUE(reason_.find("quality") != std::string::npos ||
              reason_.find("odometry") != std::string::npos)
      << reason_;
  // From then on every pose it publishes, if any, is right again: none from the old belief.
  const auto poses_after = [&] {
    std::lock_guard lock(mutex_);
    return std::count_if(poses_.begin(), poses_.end(),
                         [&](const Stamped& p) { return p.t > lost_at; });
  };
  const bool resumed = wait_until([&] { return poses_after() > 0; }, 3s);
  if (resumed) {  // its status follows the poses within 50 ms
    EXPECT_TRUE(wait_until(
        [&] {
          std::lock_guard lock(mutex_);
          return state_ == "tracking";
        },
        2s))
        << logs();
  }
  std::lock_guard lock(mutex_);
  for (const auto& p : poses_) {
    if (p.t <= lost_at) continue;
    const auto t = truth_at(truth_, p.t);
    if (t) {
      EXPECT_LT(std::hypot(p.x - t->x, p.y - t->y), 0.05) << "a pose after the kidnap";
    }
  }
  RecordProperty("relocalised_after_kidnap", resumed ? "yes" : "no");
}

}  // namespace
