// duo-stop-latency: how long a `duo stop` takes to reach the wheels (docs/performance.md,
// "Stop to the wheels"). Two duo-bridge processes drive the emulated servos of duo-sim
// (EmulatedBus, here on the steady clock so its packet stamps compare with ours) under a
// steady 100 Hz torque; each trial runs `duo stop`, takes the Stop's stamp (its write) from
// /duo/stop, and finds the first Sync Write of Goal Current 0 each servo received after it.
// Then `duo stop --release` and the torque back on. A measurement, not a test: it prints the
// figures and asserts nothing about them.
//
//   build/tests/duo-stop-latency [TRIALS] [DOMAIN]

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/control_table.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

namespace hb = duo::hardware_bridge;
using duo::services::QosProfile;
using namespace std::chrono_literals;
using Ns = std::chrono::nanoseconds;

//! Time of the first Sync Write of Goal Current 0 to servo `id` at or after `after`.
std::optional<Ns> first_zero(const hb::EmulatedBus& bus, std::uint8_t id, Ns after) {
  for (const auto& r : bus.received()) {
    const auto& p = r.packet.params;
    if (r.time < after || r.packet.instruction != hb::Instruction::kSyncWrite || p.size() < 4)
      continue;
    if ((p[0] | (p[1] << 8)) != hb::xm430::kGoalCurrent) continue;
    for (std::size_t i = 4; i + 2 < p.size(); i += 3) {
      if (p[i] == id && (p[i + 1] | (p[i + 2] << 8)) == 0) return r.time;
    }
  }
  return std::nullopt;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string domain = argc > 2 ? argv[2] : "201";
  const std::vector<std::string> robots = {"left", "right"};
  std::map<std::string, std::unique_ptr<hb::EmulatedBus>> buses;
  std::vector<std::unique_ptr<duo::test::Process>> bridges;
  duo::services::Node node("stop_latency", "/duo", std::stoi(domain));
  std::map<std::string, std::shared_ptr<duo::services::Publisher<duo_msgs::msg::WheelTorque>>>
      torque;
  std::map<std::string, std::shared_ptr<duo::services::Subscription<duo_msgs::msg::BridgeStatus>>>
      status;
  for (const auto& robot : robots) {
    hb::EmulatedBusOptions options;
    options.link = std::filesystem::temp_directory_path() / ("duo-stop-latency-" + robot);
    options.realtime_priority = 45;  // stamp arrivals promptly, as a servo would see them
    buses[robot] = std::make_unique<hb::EmulatedBus>(options);
    bridges.push_back(std::make_unique<duo::test::Process>(
        std::vector<std::string>{duo::test::bin("duo-bridge"), "--robot", robot, "--port",
                                 buses[robot]->port(), "--domain", domain}));
    torque[robot] = node.create_publisher<duo_msgs::msg::WheelTorque>(
        "/duo/" + robot + "/wheel_torque", QosProfile::reliable());
    status[robot] = node.create_subscription<duo_msgs::msg::BridgeStatus>(
        "/duo/" + robot + "/bridge_status", QosProfile::reliable());
  }
  std::mutex stops_mutex;
  std::vector<duo_msgs::msg::Stop> operator_stops;
  auto stops = node.create_subscription<duo_msgs::msg::Stop>(
      "/duo/stop", QosProfile::latched(10), [&](const duo_msgs::msg::Stop& m) {
        if (m.who() != "operator" || !m.engage()) return;
        std::lock_guard lock(stops_mutex);
        operator_stops.push_back(m);
      });
  std::atomic<bool> done{false};
  std::thread controller([&] {  // the controllers' 100 Hz command
    std::uint32_t seq = 0;
    while (!done) {
      for (const auto& robot : robots) {
        duo_msgs::msg::WheelTorque m;
        m.stamp() = duo::services::now_stamp();
        m.left(0.3);
        m.right(0.3);
        m.seq(seq);
        torque[robot]->publish(m);
      }
      ++seq;
      std::this_thread::sleep_for(10ms);  // the command's own rate, not a wait for a condition
    }
  });
  auto running = [&] {
    for (const auto& robot : robots) {
      const auto s = status[robot]->latest();
      if (!s || s->state() != "running" || s->stop_engaged()) return false;
    }
    return true;
  };
  auto driving = [&] {
    for (const auto& robot : robots) {
      if (buses[robot]->servo(1).table_value(hb::xm430::kGoalCurrent, 2) == 0) return false;
    }
    return true;
  };
  if (!duo::test::wait_until([&] { return running() && driving(); }, 30s)) {
    std::cerr << "the bridges did not come up driving\n";
    done = true;
    controller.join();
    return 1;
  }
  // The wall clock of the Stop's stamp on the steady clock of the emulator's packet stamps.
  const auto wall_minus_steady =
      std::chrono::duration_cast<Ns>(std::chrono::system_clock::now().time_since_epoch() -
                                     std::chrono::steady_clock::now().time_since_epoch());
  std::vector<double> latencies_ms;   // from the Stop's write
  std::vector<double> from_start_ms;  // from starting the `duo stop` process
  for (int trial = 0; trial < trials; ++trial) {
    for (auto& [robot, bus] : buses) bus->clear_received();
    const std::size_t heard = [&] {
      std::lock_guard lock(stops_mutex);
      return operator_stops.size();
    }();
    const auto spawned =
        std::chrono::duration_cast<Ns>(std::chrono::steady_clock::now().time_since_epoch());
    const auto stop = duo::test::run(
        {duo::test::bin("duo"), "stop", "--domain", domain, "--why", "latency trial"}, 10s);
    if (stop.exit_code != 0) std::cerr << "duo stop: " << stop.err;
    duo::test::wait_until(
        [&] {
          std::lock_guard lock(stops_mutex);
          return operator_stops.size() > heard;
        },
        2s);
    std::optional<duo_msgs::msg::Stop> m;
    {
      std::lock_guard lock(stops_mutex);
      if (operator_stops.size() > heard) m = operator_stops.back();
    }
    if (m) {
      const Ns written =
          std::chrono::duration_cast<Ns>(duo::services::from_stamp(m->stamp()).time_since_epoch()) -
          wall_minus_steady;
      for (const auto& robot : robots) {
        for (std::uint8_t id : {1, 2}) {
          if (const auto t = first_zero(*buses[robot], id, written)) {
            latencies_ms.push_back(std::chrono::duration<double, std::milli>(*t - written).count());
            from_start_ms.push_back(
                std::chrono::duration<double, std::milli>(*t - spawned).count());
          } else {
            std::cerr << "trial " << trial << ": no zero Goal Current for " << robot << " servo "
                      << int(id) << "\n";
          }
        }
      }
    } else {
      std::cerr << "trial " << trial << ": the operator's Stop was not heard\n";
    }
    const auto release =
        duo::test::run({duo::test::bin("duo"), "stop", "--release", "--domain", domain}, 10s);
    if (release.exit_code != 0) std::cerr << "duo stop --release: " << release.err;
    duo::test::wait_until([&] { return running() && driving(); }, 5s);
  }
  done = true;
  controller.join();
  if (latencies_ms.empty()) return 1;
  std::printf(
      "from the Stop's write to the first Goal Current 0 at a servo: %zu samples (%d trials x 4 "
      "servos)\n",
      latencies_ms.size(), trials);
  std::printf("  min %.2f ms, median %.2f ms, p90 %.2f ms, max %.2f ms\n",
              *std::min_element(latencies_ms.begin(), latencies_ms.end()),
              percentile(latencies_ms, 0.5), percentile(latencies_ms, 0.9),
              *std::max_element(latencies_ms.begin(), latencies_ms.end()));
  std::printf("from starting the duo stop process (discovery included):\n");
  std::printf("  min %.2f ms, median %.2f ms, p90 %.2f ms, max %.2f ms\n",
              *std::min_element(from_start_ms.begin(), from_start_ms.end()),
              percentile(from_start_ms, 0.5), percentile(from_start_ms, 0.9),
              *std::max_element(from_start_ms.begin(), from_start_ms.end()));
  return 0;
}
