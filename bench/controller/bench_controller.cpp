// duo-bench-controller [--domain N] [--seconds S] [--secure]
//  1. step time of the model-based and MRAC controllers and of a whole agent cycle;
//  2. duo-controller as a child process, tracking a plan for S seconds on pose and odometry
//     this program publishes at 100 Hz: its CPU share and RSS, and the latency from a pose
//     sample to the torque computed from it (matched by WheelTorque.pose_stamp);
//  3. in the same run, a ping-pong through a child that echoes each pose straight back
//     (the same two loopback DDS hops without the controller), for the ratio.
// --secure runs all three processes under DDS Security (docs/security.md), with a keystore made
// for the run: the agent as controller-left, this program and the echo as "bench".
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>
#include <thread>

#include "duo/common/app.hpp"
#include "duo/common/rate_loop.hpp"
#include "duo/controller/agent.hpp"
#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"
#include "duo/security/keystore.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/process.hpp"
#include "support/figure_eight.hpp"

namespace {

namespace ctl = duo::controller;
using Clock = std::chrono::steady_clock;
using duo::services::QosProfile;

struct Percentiles {
  double p50{0}, p99{0}, max{0}, mean{0};
  std::size_t n{0};
};
Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1))]; };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  p.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  p.n = v.size();
  return p;
}

double wall_now() { return duo::services::to_seconds(duo::services::now_stamp()); }

// --- 1. step times ---------------------------------------------------------------------------
Percentiles time_steps(ctl::TrackingController& c, const ctl::Reference& ref) {
  std::vector<double> us;
  ctl::ControlInput in;
  const int n = 200000;
  us.reserve(n);
  double sink = 0;
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * (k % 5000);
    in.ref = ref.at(t);
    in.q = in.ref.q + ctl::Vec3(0.003, -0.002, 0.01);
    in.v = in.ref.v;
    const auto t0 = Clock::now();
    const auto out = c.compute(in);
    const auto t1 = Clock::now();
    sink += out.torque.left;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (sink == 12345.678) std::printf(" ");  // keep the work observable
  return percentiles(us);
}

// --- 2. the agent as a process ---------------------------------------------------------------
struct ProcStats {
  double cpu_seconds{0};
  double rss_mb{0}, hwm_mb{0};
};
ProcStats proc_stats(pid_t pid) {
  ProcStats s;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  std::istringstream is(line.substr(line.rfind(')') + 2));
  std::vector<std::string> f((std::istream_iterator<std::string>(is)),
                             std::istream_iterator<std::string>());
  const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  if (f.size() > 13) s.cpu_seconds = (std::stod(f[11]) + std::stod(f[12])) / tick;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) s.rss_mb = std::stod(line.substr(6)) / 1024.0;
    if (line.rfind("VmHWM:", 0) == 0) s.hwm_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return s;
}

std::string self_path() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buf, static_cast<std::size_t>(n));
}

int echo_main(int domain) {
  duo::app::install_signal_handlers();
  duo::services::Node node("bench_echo", "/bench", domain);
  auto pub =
      node.create_publisher<geometry_msgs::msg::PoseStamped>("pong", QosProfile::reliable(1));
  auto sub = node.create_subscription<geometry_msgs::msg::PoseStamped>(
      "ping", QosProfile::sensor(),
      [&](const geometry_msgs::msg::PoseStamped& m) { pub->publish(m); });
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(100))) {
  }
  return 0;
}

//! A keystore for one run, removed after it: every standard identity, and "bench" with this
//! program's and its echo's topics.
class BenchKeystore {
 public:
  BenchKeystore()
      : dir_(std::filesystem::temp_directory_path() /
             ("duo-bench-keystore-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(dir_);
    duo::security::create_keystore(dir_);
    duo::security::IdentityOptions bench;
    bench.grant = duo::security::Grant{{"rt/duo/left/pose", "rt/duo/left/odom", "rt/duo/plan",
                                        "rt/bench/ping", "rt/bench/pong", "ros_discovery_info"},
                                       {"rt/duo/*", "rt/bench/*", "ros_discovery_info"}};
    duo::security::create_identity(dir_, "bench", bench);
  }
  ~BenchKeystore() { std::filesystem::remove_all(dir_); }
  BenchKeystore(const BenchKeystore&) = delete;
  BenchKeystore& operator=(const BenchKeystore&) = delete;
  std::string path() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Controller benchmarks (docs/performance.md)", "duo-bench-controller"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  double seconds = 20.0;
  bool echo = false;
  std::string controller = "mrac";
  app.add_option("--seconds", seconds, "how long the agent runs")->check(CLI::PositiveNumber);
  app.add_option("--controller", controller, "mrac|model for the process run");
  int realtime_priority = 0;
  app.add_option("--realtime-priority", realtime_priority,
                 "the agent's controller.realtime_priority (0: normal scheduling)");
  app.add_flag("--echo", echo, "internal: be the ping-pong echo");
  bool secure = false;
  app.add_flag("--secure", secure,
               "run under DDS Security, with a keystore made for the run (docs/security.md)");
  return duo::app::run(app, argc, argv, common, [&]() -> int {
    const int domain = duo::app::resolve_domain(common.domain);
    if (echo) return echo_main(domain);

    // 1. Step times.
    const ctl::Reference ref(ctl::testing::figure_eight({}));
    ctl::ModelBasedController model({});
    ctl::MracController mrac({});
    const auto pm = time_steps(model, ref), pa = time_steps(mrac, ref);
    std::printf("\n1. controller step (compute(), 200000 calls) [us]\n");
    std::printf("| controller | mean | p50 | p99 | max |\n|---|---|---|---|---|\n");
    std::printf("| model (Eq. 18) | %.2f | %.2f | %.2f | %.1f |\n", pm.mean, pm.p50, pm.p99,
                pm.max);
    std::printf("| mrac (Eqs. 21-26) | %.2f | %.2f | %.2f | %.1f |\n", pa.mean, pa.p50, pa.p99,
                pa.max);

    // 2. + 3. Processes.
    std::unique_ptr<BenchKeystore> keystore;
    std::vector<std::string> agent_security = {"--security", "off"};
    std::vector<std::string> echo_security = {"--security", "off"};
    if (secure) {
      keystore = std::make_unique<BenchKeystore>();
      duo::app::set_dds_security(duo::app::DdsSecurity{keystore->path(), "bench", "--secure"});
      agent_security = {"--security", keystore->path()};
      echo_security = {"--security", keystore->path(), "--identity", "bench"};
    }
    std::printf("\n(DDS Security %s)\n", secure ? "on" : "off");
    const std::string cfg = "/tmp/duo-bench-controller-" + std::to_string(getpid()) + ".yaml";
    std::ofstream(cfg) << "controller: {require_partner: false, realtime_priority: "
                       << realtime_priority << "}\n";
    std::vector<std::string> agent_argv = {std::string(DUO_BIN_DIR) + "/duo-controller",
                                           "--robot",
                                           "left",
                                           "--controller",
                                           controller,
                                           "--domain",
                                           std::to_string(domain),
                                           "--config",
                                           cfg,
                                           "--log-level",
                                           "warn"};
    agent_argv.insert(agent_argv.end(), agent_security.begin(), agent_security.end());
    duo::test::Process agent(agent_argv);
    std::vector<std::string> echo_argv = {self_path(), "--echo", "--domain",
                                          std::to_string(domain)};
    echo_argv.insert(echo_argv.end(), echo_security.begin(), echo_security.end());
    duo::test::Process echo_proc(echo_argv);
    duo::services::Node node("bench", "/duo/left", domain);
    auto pose_pub =
        node.create_publisher<geometry_msgs::msg::PoseStamped>("pose", QosProfile::sensor());
    auto odom_pub = node.create_publisher<nav_msgs::msg::Odometry>("odom", QosProfile::sensor());
    auto plan_pub =
        node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched(1));
    auto ping_pub =
        node.create_publisher<geometry_msgs::msg::PoseStamped>("/bench/ping", QosProfile::sensor());
    std::mutex mutex;
    std::map<double, Clock::time_point> sent;  // pose stamp -> when sent (steady)
    std::vector<double> latency_us, pingpong_us;
    auto torque_sub = node.create_subscription<duo_msgs::msg::WheelTorque>(
        "wheel_torque", QosProfile::reliable(1), [&](const duo_msgs::msg::WheelTorque& m) {
          const auto now = Clock::now();
          const double key = duo::services::to_seconds(m.pose_stamp());
          std::lock_guard lock(mutex);
          const auto it = sent.find(key);
          if (it != sent.end()) {
            latency_us.push_back(
                std::chrono::duration<double, std::micro>(now - it->second).count());
            sent.erase(sent.begin(), std::next(it));
          }
        });
    std::map<double, Clock::time_point> pinged;
    auto pong_sub = node.create_subscription<geometry_msgs::msg::PoseStamped>(
        "/bench/pong", QosProfile::reliable(1), [&](const geometry_msgs::msg::PoseStamped& m) {
          const auto now = Clock::now();
          const double key = duo::services::to_seconds(m.header().stamp());
          std::lock_guard lock(mutex);
          const auto it = pinged.find(key);
          if (it != pinged.end()) {
            pingpong_us.push_back(
                std::chrono::duration<double, std::micro>(now - it->second).count());
            pinged.erase(pinged.begin(), std::next(it));
          }
        });
    if (!plan_pub->wait_for_subscribers(1, std::chrono::seconds(15)) ||
        !ping_pub->wait_for_subscribers(1, std::chrono::seconds(15))) {
      std::fprintf(stderr, "error: duo-controller or the echo did not come up\n");
      return duo::app::kExitFailed;
    }
    // A plan that holds the robot where it stands for longer than the run: the agent tracks
    // (and computes from every pose) the whole time.
    duo_msgs::msg::DuoPlan plan;
    plan.plan_id(1);
    plan.left_robot("left");
    plan.right_robot("right");
    const double start = wall_now() + 1.0;
    plan.start_time() = duo::services::stamp_from_seconds(start);
    for (int i = 0; i <= static_cast<int>((seconds + 5) / 0.2); ++i) {
      duo_msgs::msg::TrajectoryPoint p;
      p.t(0.2 * i);
      p.x(1.0);
      p.y(1.0);
      plan.left().push_back(p);
      plan.right().push_back(p);
    }
    plan_pub->publish(plan);
    const auto publish_inputs = [&](bool ping) {
      geometry_msgs::msg::PoseStamped pose;
      pose.header().stamp() = duo::services::now_stamp();
      pose.pose().position().x(1.0);
      pose.pose().position().y(1.0);
      pose.pose().orientation().w(1.0);
      nav_msgs::msg::Odometry odom;
      odom.header().stamp() = pose.header().stamp();
      odom_pub->publish(odom);
      const double key = duo::services::to_seconds(pose.header().stamp());
      {
        std::lock_guard lock(mutex);
        (ping ? pinged : sent)[key] = Clock::now();
      }
      (ping ? ping_pub : pose_pub)->publish(pose);
    };
    // Inputs at 100 Hz, plus a ping at 100 Hz half a period later (so they do not queue).
    duo::common::RateLoop loop(std::chrono::milliseconds(5));
    long cycle = 0;
    ProcStats before, after;
    Clock::time_point measure_start;
    const double warmup = 2.0;
    loop.run([&](Clock::time_point now) {
      const double t = wall_now() - start;
      if (cycle == static_cast<long>((1.0 + warmup) / 0.005)) {
        std::lock_guard lock(mutex);
        latency_us.clear();
        pingpong_us.clear();
        before = proc_stats(agent.pid());
        measure_start = now;
      }
      publish_inputs(cycle % 2 == 1);
      ++cycle;
      return t < seconds + warmup;
    });
    after = proc_stats(agent.pid());
    const double wall = std::chrono::duration<double>(Clock::now() - measure_start).count();
    agent.signal(SIGINT);
    agent.wait(std::chrono::seconds(10));
    std::remove(cfg.c_str());
    std::vector<double> lat, ping;
    {
      std::lock_guard lock(mutex);
      lat = latency_us;
      ping = pingpong_us;
    }
    const auto pl = percentiles(lat), pp = percentiles(ping);
    std::printf(
        "\n2. duo-controller (%s, realtime_priority %d) over %.0f s tracking, "
        "pose+odom at 100 Hz\n",
        controller.c_str(), realtime_priority, wall);
    std::printf("| CPU (of one core) | RSS now | RSS peak |\n|---|---|---|\n");
    std::printf("| %.1f %% | %.1f MB | %.1f MB |\n",
                100.0 * (after.cpu_seconds - before.cpu_seconds) / wall, after.rss_mb,
                after.hwm_mb);
    std::printf("\n3. latency over loopback DDS [us]\n");
    std::printf("| path | samples | p50 | p99 | max |\n|---|---|---|---|---|\n");
    std::printf("| pose -> duo-controller -> wheel_torque | %zu | %.0f | %.0f | %.0f |\n", pl.n,
                pl.p50, pl.p99, pl.max);
    std::printf("| ping -> echo -> pong (same two hops) | %zu | %.0f | %.0f | %.0f |\n", pp.n,
                pp.p50, pp.p99, pp.max);
    if (pp.p50 > 0) {
      std::printf("| ratio controller / ping-pong | | %.2f | %.2f | |\n", pl.p50 / pp.p50,
                  pl.p99 / pp.p99);
    }
    return 0;
  });
}
