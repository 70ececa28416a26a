// duo-localizer --robot left|right [--port DEV] (--scenario S | --map MAP.yaml) [--start X,Y,PHI]
//               [--config FILE] [--robot-description FILE] [--print-config]
// One robot's localiser (docs/localization.md): its LDS-01 on the serial port, matched against
// the known map at every revolution and fused with the bridge's wheel odometry. Publishes
// /duo/<robot>/pose and pose_with_covariance at the odometry's rate while it trusts the pose,
// /duo/<robot>/scan, and /duo/<robot>/localizer_status.

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "duo/localizer/lds01_driver.hpp"
#include "duo/localizer/localization.hpp"
#include "duo/localizer/localizer_config.hpp"
#include "duo/localizer/map_aligner.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "localizer_messages.hpp"

namespace {

namespace loc = duo::localizer;
using duo::services::QosProfile;

struct Options {
  duo::app::CommonOptions common;
  std::string robot;
  std::optional<std::string> port;
  std::string scenario;
  std::string map;
  std::optional<std::string> start;
  std::string robot_description;
};

void add_options(CLI::App& cli, Options& o) {
  duo::app::add_common_options(cli, o.common);
  duo::app::add_robot_description_option(cli, o.robot_description);
  cli.add_option("--robot", o.robot, "which robot: its topics live under /duo/<robot>")
      ->check(CLI::IsMember({"left", "right"}));
  cli.add_option("--port", o.port, "the LDS-01's serial device (default: the config's)");
  auto* scenario = cli.add_option("--scenario", o.scenario,
                                  "the scenario: its map, and this robot's start pose");
  auto* map = cli.add_option("--map", o.map, "a map_server map file (MAP.yaml) instead");
  scenario->excludes(map);
  cli.add_option("--start", o.start,
                 "the start pose X,Y,PHI [m, m, rad] (default: the scenario's, else /duo/plan's)");
}

//! Everything read and checked before anything starts (one line and exit 2 on a refusal).
struct Setup {
  loc::LocalizerConfig config;
  duo::RobotDescription robot;
  duo::core::OccupancyGrid grid;
  std::optional<duo::core::Pose2> start;
  std::string map_source;
};

duo::core::Pose2 parse_start(const std::string& text) {
  duo::core::Pose2 p;
  char c1 = 0, c2 = 0, rest = 0;
  const int n =
      std::sscanf(text.c_str(), "%lf %c %lf %c %lf %c", &p.x, &c1, &p.y, &c2, &p.phi, &rest);
  if (n != 5 || c1 != ',' || c2 != ',' || !std::isfinite(p.x) || !std::isfinite(p.y) ||
      !std::isfinite(p.phi)) {
    throw duo::config::ConfigError("command line", "--start",
                                   "must be X,Y,PHI (three numbers), got \"" + text + "\"");
  }
  return p;
}

Setup load_setup(const Options& o) {
  Setup s;
  s.config = duo::config::read_file<loc::LocalizerConfig>(o.common.config, "localizer");
  if (!o.robot.empty()) s.config.robot = o.robot;
  if (o.port) s.config.port = *o.port;
  duo::config::validate(s.config, "command line", "localizer");
  s.robot = duo::load_robot_description(o.robot_description);
  if (!o.scenario.empty()) {
    const auto scenario = duo::core::load_scenario(o.scenario, s.robot);
    s.grid = scenario.grid;
    s.start = s.config.robot == "left" ? scenario.start_left : scenario.start_right;
    s.map_source = "scenario " + scenario.name;
  } else if (!o.map.empty()) {
    s.grid = duo::core::load_map_file(o.map);
    s.map_source = "map " + o.map;
  }
  if (o.start) s.start = parse_start(*o.start);
  return s;
}

std::string effective_yaml(const Setup& s) {
  return duo::config::to_yaml(s.config, "localizer") + duo::config::to_yaml(s.robot, "robot");
}

std::string other_robot(const std::string& robot) { return robot == "left" ? "right" : "left"; }

//! The program's DDS side: odometry, the other robot's pose and the plan in; pose, scan and
//! status out.
class LocalizerNode {
 public:
  LocalizerNode(loc::Localization& localization, const Setup& setup, int domain)
      : loc_(localization),
        robot_(setup.config.robot),
        have_start_(setup.start.has_value()),
        min_publish_gap_(0.9 / setup.config.publish_rate),
        node_("localizer", "/duo/" + robot_, domain) {
    pose_pub_ =
        node_.create_publisher<geometry_msgs::msg::PoseStamped>("pose", QosProfile::sensor());
    pose_cov_pub_ = node_.create_publisher<geometry_msgs::msg::PoseWithCovarianceStamped>(
        "pose_with_covariance", QosProfile::sensor());
    scan_pub_ = node_.create_publisher<sensor_msgs::msg::LaserScan>("scan", QosProfile::sensor());
    status_pub_ = node_.create_publisher<duo_msgs::msg::LocalizerStatus>("localizer_status",
                                                                         QosProfile::reliable(1));
    subscriptions_.push_back(node_.create_subscription<nav_msgs::msg::Odometry>(
        "odom", QosProfile::sensor(), [this](const nav_msgs::msg::Odometry& m) { on_odom(m); }));
    subscriptions_.push_back(node_.create_subscription<geometry_msgs::msg::PoseStamped>(
        "/duo/" + other_robot(robot_) + "/pose", QosProfile::sensor(),
        [this](const geometry_msgs::msg::PoseStamped& m) {
          loc_.set_other_robot(loc::app::to_timed_pose(m));
        }));
    if (!have_start_) {
      subscriptions_.push_back(node_.create_subscription<duo_msgs::msg::DuoPlan>(
          "/duo/plan", QosProfile::latched(1),
          [this](const duo_msgs::msg::DuoPlan& m) { on_plan(m); }));
    }
  }
  ~LocalizerNode() { subscriptions_.clear(); }

  void publish_scan(const loc::Revolution& rev) {
    scan_pub_->publish(loc::app::to_scan_message(rev, robot_ + "/base_scan"));
  }
  void publish_status(const loc::app::StatusExtras& extras) {
    status_pub_->publish(loc::app::to_status_message(loc_.status(), extras));
  }

 private:
  void on_odom(const nav_msgs::msg::Odometry& m) {
    const loc::TimedPose odom = loc::app::to_timed_pose(m);
    loc_.add_odometry(odom);
    const auto estimate = loc_.pose_for(odom);
    if (!estimate) return;
    {
      std::lock_guard lock(publish_mutex_);
      if (odom.time - last_published_ < min_publish_gap_) return;
      last_published_ = odom.time;
    }
    pose_pub_->publish(loc::app::to_pose_message(*estimate, odom.time));
    pose_cov_pub_->publish(loc::app::to_pose_with_covariance_message(*estimate, odom.time));
  }

  //! Without a start of its own, the plan's first point for this robot is where it starts.
  void on_plan(const duo_msgs::msg::DuoPlan& m) {
    const auto& points = m.left_robot() == robot_    ? m.left()
                         : m.right_robot() == robot_ ? m.right()
                                                     : m.left();
    if (points.empty() || (m.left_robot() != robot_ && m.right_robot() != robot_)) return;
    const duo::core::Pose2 start{points.front().x(), points.front().y(), points.front().phi()};
    loc_.set_start(start);
    duo::log::get("localizer")
        ->info("start pose from plan {}: ({:.3f}, {:.3f}, {:.3f})", m.plan_id(), start.x, start.y,
               start.phi);
  }

  loc::Localization& loc_;
  std::string robot_;
  bool have_start_;
  double min_publish_gap_;
  std::mutex publish_mutex_;
  double last_published_{0.0};
  duo::services::Node node_;
  std::shared_ptr<duo::services::Publisher<geometry_msgs::msg::PoseStamped>> pose_pub_;
  std::shared_ptr<duo::services::Publisher<geometry_msgs::msg::PoseWithCovarianceStamped>>
      pose_cov_pub_;
  std::shared_ptr<duo::services::Publisher<sensor_msgs::msg::LaserScan>> scan_pub_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::LocalizerStatus>> status_pub_;
  std::vector<std::shared_ptr<void>> subscriptions_;
};

//! The scan rate over the last revolutions, the last scan's latency and all of them (for the
//! summary at stop).
class ScanTiming {
 public:
  void record(double end_time, double latency_s) {
    std::lock_guard lock(mutex_);
    if (latencies_.size() < kKept) latencies_.push_back(latency_s);
    if (last_end_ > 0 && end_time > last_end_) {
      const double rate = 1.0 / (end_time - last_end_);
      rate_ = rate_ > 0 ? 0.8 * rate_ + 0.2 * rate : rate;
    }
    last_end_ = end_time;
    latency_ms_ = latency_s * 1e3;
  }
  std::pair<double, double> rate_and_latency() const {
    std::lock_guard lock(mutex_);
    return {rate_, latency_ms_};
  }
  //! "N scans, latency median/p90/max ..." over every scan so far.
  std::string summary() const {
    std::lock_guard lock(mutex_);
    if (latencies_.empty()) return "no scans";
    std::vector<double> l = latencies_;
    std::sort(l.begin(), l.end());
    const auto at = [&l](double q) {
      return l[static_cast<std::size_t>(q * (l.size() - 1))] * 1e3;
    };
    return fmt::format(
        "{} scans, scan end to corrected pose median {:.1f} ms, p90 {:.1f} ms, "
        "max {:.1f} ms (the first, with the start's search: {:.1f} ms)",
        l.size(), at(0.5), at(0.9), l.back() * 1e3, latencies_.front() * 1e3);
  }

 private:
  static constexpr std::size_t kKept = 1 << 20;
  mutable std::mutex mutex_;
  std::vector<double> latencies_;
  double last_end_{0}, rate_{0}, latency_ms_{0};
};

//! CPU time as a share of one core since `since`, and the peak RSS: what a Pi must carry.
std::string resource_use(std::chrono::steady_clock::time_point since) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  const double cpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  return fmt::format("CPU {:.1f} s in {:.1f} s ({:.1f} % of a core), peak RSS {:.1f} MB", cpu, wall,
                     wall > 0 ? 100.0 * cpu / wall : 0.0, usage.ru_maxrss / 1024.0);
}

int run(const Options& o, const Setup& setup) {
  auto log = duo::log::get("localizer");
  if (setup.grid.width() == 0) {
    throw std::invalid_argument("duo-localizer: --scenario or --map is required (the map)");
  }
  const duo::core::DistanceField field(setup.grid);
  loc::Localization localization(
      setup.config, std::make_unique<loc::MapAligner>(field, setup.config.matcher, setup.robot));
  if (setup.start) localization.set_start(*setup.start);
  LocalizerNode node(localization, setup, duo::app::resolve_domain(o.common.domain));
  log->info("{}: {} ({} x {} cells of {} m), start {}", setup.config.robot, setup.map_source,
            setup.grid.width(), setup.grid.height(), setup.grid.resolution(),
            setup.start ? fmt::format("({:.3f}, {:.3f}, {:.3f})", setup.start->x, setup.start->y,
                                      setup.start->phi)
                        : std::string("from /duo/plan"));

  ScanTiming timing;
  const auto started = std::chrono::steady_clock::now();
  std::atomic<bool> status_due{false};
  const auto on_revolution = [&](const loc::Revolution& rev) {
    node.publish_scan(rev);
    const loc::ScanOutcome out = localization.process(rev);
    timing.record(rev.end_time(), duo::services::wall_seconds() - rev.end_time());
    if (out.state_changed) {
      (out.state == loc::LocalizationState::kTracking ? log->info("{}", out.message)
                                                      : log->warn("{}", out.message));
      status_due = true;
    }
  };
  // The driver logs the scanner's comings and goings; the status goes out at once.
  const auto on_state = [&](bool, const std::string&) { status_due = true; };
  duo::app::install_signal_handlers();
  loc::Lds01DriverOptions driver_options;
  driver_options.port = setup.config.port;
  driver_options.clock = [] { return duo::services::wall_seconds(); };  // the stamps' clock
  loc::Lds01Driver driver(driver_options, on_revolution, on_state);     // opens, sends 'b'
  duo::app::notify_ready();

  const auto extras = [&] {
    const auto stats = driver.stats();
    const auto [rate, latency] = timing.rate_and_latency();
    const auto& d = stats.decoder;
    return loc::app::StatusExtras{setup.config.robot,
                                  setup.config.port,
                                  d.packets_rejected + d.packets_missing + d.revolutions_cut,
                                  stats.reconnects,
                                  rate,
                                  latency};
  };
  const auto period =
      std::chrono::milliseconds(static_cast<long>(std::lround(1000.0 / setup.config.status_rate)));
  auto next = std::chrono::steady_clock::now();
  while (!duo::app::shutdown_requested()) {
    if (const auto out = localization.check_silence(duo::services::wall_seconds());
        out.state_changed) {
      log->warn("{}", out.message);
    }
    node.publish_status(extras());
    duo::app::notify_watchdog();
    next += period;
    // A change of state goes out within 50 ms, not at the next tick; a silent scanner is
    // found lost within 50 ms too.
    while (!status_due && std::chrono::steady_clock::now() < next &&
           !duo::app::wait_for_shutdown(std::chrono::milliseconds(50))) {
      if (const auto out = localization.check_silence(duo::services::wall_seconds());
          out.state_changed) {
        log->warn("{}", out.message);
        status_due = true;
      }
    }
    status_due = false;
  }
  duo::app::notify_stopping();
  driver.stop();  // 'e': the scanner's motor stops
  node.publish_status(extras());
  log->info("stopped: {}; {}", timing.summary(), resource_use(started));
  return duo::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "duo-localizer: one robot's pose from its LDS-01 on the known map and its wheel "
      "odometry",
      "duo-localizer"};
  Options o;
  add_options(cli, o);
  return duo::app::run(cli, argc, argv, o.common, [&]() -> int {
    const Setup setup = load_setup(o);
    duo::app::set_default_identity("localiser-" + setup.config.robot);
    if (duo::app::print_config(cli, o.common, effective_yaml(setup))) return duo::app::kExitOk;
    if (o.robot.empty()) throw std::invalid_argument("duo-localizer: --robot is required");
    return run(o, setup);
  });
}
