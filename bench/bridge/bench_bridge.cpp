// bench_bridge: duo-bridge (the real program, its own process) against the emulated servos
// on a pty in this process, for a fixed time, with torque commands at 100 Hz as the
// controller sends them. The cycle periods are measured on the wire: the emulator stamps
// every Sync Write it receives. Prints a markdown table for docs/performance.md.

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "duo/common/rate_loop.hpp"
#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace hb = duo::hardware_bridge;
using namespace std::chrono_literals;

namespace {

struct ProcUsage {
  double cpu_s{0};   // user + system [s]
  double rss_mb{0};  // VmRSS
  double hwm_mb{0};  // VmHWM (peak)
};

ProcUsage proc_usage(pid_t pid) {
  ProcUsage u;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
  const auto close = text.rfind(')');
  if (close != std::string::npos) {
    std::istringstream in(text.substr(close + 2));
    std::string field;
    std::vector<std::string> fields;
    while (in >> field) fields.push_back(field);
    if (fields.size() > 12) {
      const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
      u.cpu_s = (std::stod(fields[11]) + std::stod(fields[12])) / tick;
    }
  }
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) u.rss_mb = std::stod(line.substr(6)) / 1024.0;
    if (line.rfind("VmHWM:", 0) == 0) u.hwm_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return u;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Cycle rate, jitter, bytes per cycle, CPU and RSS of duo-bridge against the "
      "emulated servos",
      "bench_bridge"};
  double seconds = 60;
  bool fallback = false;
  std::string program = std::string(DUO_BIN_DIR) + "/duo-bridge";
  app.add_option("--seconds", seconds, "how long to measure")->check(CLI::PositiveNumber);
  app.add_flag("--sync-read", fallback, "servo 2 without Fast Sync Read (firmware 44)");
  app.add_option("--bridge", program, "the duo-bridge program");
  CLI11_PARSE(app, argc, argv);

  duo::test::DomainLease lease;
  hb::EmulatedBusOptions options;
  options.link = "/tmp/duo-bench-bridge-" + std::to_string(::getpid());
  options.realtime_priority = 45;  // answer like hardware: promptly
  options.record_limit = static_cast<std::size_t>(seconds * 500 * 2 * 1.2) + 10000;
  if (fallback) options.servos[1].firmware_version = 44;
  hb::EmulatedBus bus(options);
  for (std::uint8_t id : {1, 2}) {
    // A wheel with its gearbox: ~2e-3 kg m² reflected, viscous friction.
    bus.servo(id).set_motor_model(std::make_unique<hb::InertiaMotorModel>(0.002, 0.02));
  }

  duo::services::Node node("bench", "/duo/left", lease.id());
  auto torque = node.create_publisher<duo_msgs::msg::WheelTorque>(
      "wheel_torque", duo::services::QosProfile::reliable());
  auto status = node.create_subscription<duo_msgs::msg::BridgeStatus>(
      "bridge_status", duo::services::QosProfile::reliable());

  duo::test::Process bridge({program, "--robot", "left", "--port", options.link.string(),
                             "--domain", std::to_string(lease.id()), "--log-level", "warn"});
  if (!duo::test::wait_until(
          [&] {
            const auto s = status->latest();
            return s && s->state() == "running";
          },
          20s)) {
    std::fprintf(stderr, "duo-bridge did not start:\n%s\n", bridge.err().c_str());
    return 1;
  }
  // Let it settle (DDS discovery, first health reads), then measure.
  duo::test::wait_until([&] { return status->latest()->cycle().cycles() > 1000; }, 10s);
  bus.clear_received();
  const auto bus0 = bus.stats();
  const auto use0 = proc_usage(bridge.pid());
  const auto t0 = std::chrono::steady_clock::now();

  duo::common::RateLoop commands(10ms);
  std::uint32_t seq = 0;
  // The bridge's own period statistics cover its last 5000 cycles (10 s): take one window
  // every 10 s, and report the worst.
  std::vector<duo_msgs::msg::LoopStats> windows;
  const auto end = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(seconds));
  commands.run([&](auto now) {
    duo_msgs::msg::WheelTorque m;
    m.stamp() = duo::services::now_stamp();
    const double t = std::chrono::duration<double>(now - t0).count();
    m.left(0.3 * std::sin(2 * M_PI * 0.5 * t));
    m.right(0.3 * std::cos(2 * M_PI * 0.5 * t));
    m.seq(seq++);
    torque->publish(m);
    if (seq % 1000 == 0) {
      if (const auto st = status->latest()) windows.push_back(st->cycle());
    }
    return now < end;
  });

  const auto t1 = std::chrono::steady_clock::now();
  const auto bus1 = bus.stats();
  const auto use1 = proc_usage(bridge.pid());
  const auto last = status->latest();
  bridge.signal(SIGTERM);
  bridge.wait(10s);

  // Periods between consecutive Goal Current Sync Writes, as the servos saw them.
  std::vector<double> periods;
  std::optional<std::chrono::nanoseconds> previous;
  std::size_t cycles = 0;
  for (const auto& r : bus.received()) {
    if (r.packet.instruction != hb::Instruction::kSyncWrite) continue;
    const auto& p = r.packet.params;
    if (p.size() < 2 || (p[0] | (p[1] << 8)) != hb::xm430::kGoalCurrent) continue;
    ++cycles;
    if (previous) periods.push_back(std::chrono::duration<double>(r.time - *previous).count());
    previous = r.time;
  }
  std::vector<double> jitter;
  for (double p : periods) jitter.push_back(std::abs(p - 0.002));
  const double wall = std::chrono::duration<double>(t1 - t0).count();
  const double bytes =
      static_cast<double>((bus1.bytes_in - bus0.bytes_in) + (bus1.bytes_out - bus0.bytes_out));
  double mean = 0;
  for (double p : periods) mean += p;
  mean = periods.empty() ? 0 : mean / static_cast<double>(periods.size());

  std::printf("| quantity | value |\n|---|---|\n");
  std::printf("| measured for | %.1f s, %zu cycles (%s) |\n", wall, cycles,
              fallback ? "Sync Read fallback" : "Fast Sync Read");
  std::printf("| cycle rate (at the servos) | %.2f Hz |\n", periods.empty() ? 0.0 : 1.0 / mean);
  std::printf("| period at the servos p50 / p99 / max | %.3f / %.3f / %.3f ms |\n",
              percentile(periods, 0.5) * 1e3, percentile(periods, 0.99) * 1e3,
              percentile(periods, 1.0) * 1e3);
  std::printf(
      "| jitter at the servos abs(period - 2 ms) p50 / p99 / max | %.3f / %.3f / %.3f ms |\n",
      percentile(jitter, 0.5) * 1e3, percentile(jitter, 0.99) * 1e3, percentile(jitter, 1.0) * 1e3);
  std::printf("| bytes on the wire per cycle | %.1f (bridge reports %u) |\n",
              cycles ? bytes / static_cast<double>(cycles) : 0.0,
              last ? last->bytes_per_cycle() : 0u);
  double worst_p99 = 0, worst_max = 0, worst_p50 = 0;
  for (const auto& w : windows) {
    worst_p50 = std::max(worst_p50, w.period_p50());
    worst_p99 = std::max(worst_p99, w.period_p99());
    worst_max = std::max(worst_max, w.period_max());
  }
  std::printf(
      "| bridge loop period p50 / p99 / max (worst 10 s window of %zu) | %.3f / %.3f / %.3f ms |\n",
      windows.size(), worst_p50 * 1e3, worst_p99 * 1e3, worst_max * 1e3);
  std::printf("| bridge loop jitter p99 (p99 period - 2 ms) | %.3f ms |\n", worst_p99 * 1e3 - 2.0);
  std::printf("| bridge loop rate | %.2f Hz |\n", last ? last->cycle().rate_hz() : 0.0);
  std::printf("| overruns / bus errors | %llu / %llu |\n",
              last ? static_cast<unsigned long long>(last->cycle().overruns()) : 0ULL,
              last ? static_cast<unsigned long long>(last->bus_errors()) : 0ULL);
  std::printf("| duo-bridge CPU | %.1f %% of one core |\n",
              100.0 * (use1.cpu_s - use0.cpu_s) / wall);
  std::printf("| duo-bridge RSS (peak) | %.1f MB (%.1f MB) |\n", use1.rss_mb, use1.hwm_mb);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) {
    std::printf("| machine load average (1 min) | %.2f on %ld cores |\n", load[0],
                sysconf(_SC_NPROCESSORS_ONLN));
  }
  if (!bridge.err().empty()) std::fprintf(stderr, "duo-bridge said:\n%s", bridge.err().c_str());
  return 0;
}
