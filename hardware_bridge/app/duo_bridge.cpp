// duo-bridge: one robot's two wheels on DDS. Subscribes /duo/<robot>/wheel_torque and
// /duo/stop; publishes joint_states (500 Hz), odom (100 Hz) and bridge_status (10 Hz).
// Everything that is not DDS lives in tetherduo::hardware_bridge (see docs/hardware_bridge.md).

#include <atomic>
#include <cmath>
#include <thread>

#include "bridge_messages.hpp"
#include "outbox.hpp"
#include "duo/hardware_bridge/bridge.hpp"
#include "duo/hardware_bridge/realtime.hpp"
#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/common/rate_loop.hpp"

namespace hb = duo::hardware_bridge;
using duo::services::QosProfile;

int main(int argc, char** argv) {
  CLI::App cli{"Dynamixel XM430 wheel bridge: torque commands in, wheel states out",
               "duo-bridge"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(cli, common);
  std::string robot;
  std::string port;
  int baud = 0;
  cli.add_option("--robot", robot, "which robot: its topics live under /duo/<robot>")
      ->required()
      ->check(CLI::IsMember({"left", "right"}));
  cli.add_option("--port", port, "serial device of the Dynamixel bus (default: the config's)");
  cli.add_option("--baud", baud, "bus baud rate (default: the config's, 1000000)");

  return duo::app::run(cli, argc, argv, common, [&] {
    auto log = duo::log::get("bridge");
    hb::BridgeConfig config;
    try {
      config = hb::load_bridge_config(common.config);
    } catch (const duo::config::ConfigError& e) {
      throw std::invalid_argument(e.what());  // a bad config is bad input: exit code 2
    }
    config.robot = robot;
    if (!port.empty()) config.port = port;
    if (baud != 0) config.baud = baud;
    config.validate();

    duo::app::install_signal_handlers();
    duo::services::Node node("bridge", "/duo/" + robot, duo::app::resolve_domain(common.domain));
    auto joint_pub = node.create_publisher<sensor_msgs::msg::JointState>("joint_states",
                                                                         QosProfile::sensor());
    auto odom_pub = node.create_publisher<nav_msgs::msg::Odometry>("odom", QosProfile::sensor());
    auto status_pub = node.create_publisher<duo_msgs::msg::BridgeStatus>(
        "bridge_status", QosProfile::reliable());

    hb::Bridge bridge(config);
    std::atomic<std::uint64_t> refused{0};
    auto torque_sub = node.create_subscription<duo_msgs::msg::WheelTorque>(
        "wheel_torque", QosProfile::reliable(),
        [&](const duo_msgs::msg::WheelTorque& m) {
          if (!bridge.command(m.left(), m.right(), std::chrono::steady_clock::now()) &&
              refused.fetch_add(1) % 100 == 0) {
            log->warn("refused a non-finite wheel_torque (seq {}): left {} right {}", m.seq(),
                      m.left(), m.right());
          }
        });
    auto stop_sub = node.create_subscription<duo_msgs::msg::Stop>(
        "/duo/stop", QosProfile::reliable(10),
        [&](const duo_msgs::msg::Stop& m) { bridge.stop(m.engage(), m.who(), m.why()); });

    const auto period = std::chrono::nanoseconds(static_cast<long>(std::llround(1e9 / config.cycle_rate)));
    const auto odom_every = std::max<long>(1, std::lround(config.cycle_rate / config.odom_rate));
    const auto status_every = std::max<long>(1, std::lround(config.cycle_rate / config.status_rate));
    duo::common::RateLoop loop(period);
    hb::app::Outbox outbox;
    std::thread loop_thread([&] {
      if (const auto why = hb::set_realtime_priority(config.realtime_priority); !why.empty()) {
        log->warn("cycle thread stays at normal priority (SCHED_FIFO {} refused: {}): expect "
                  "millisecond jitter on a loaded machine",
                  config.realtime_priority, why);
      }
      long n = 0;
      loop.run([&](auto now) {
        try {
          hb::app::OutboxItem item;
          item.sample = bridge.step(now);
          item.odometry = item.sample && n % odom_every == 0;
          if (n % status_every == 0) {
            item.status = bridge.status();
            item.loop = loop.stats();
          }
          if (item.sample || item.status) outbox.push(std::move(item));
        } catch (const std::exception& e) {
          // Nothing escapes the loop: a fault here must not stop the wheels' safety logic.
          log->error("cycle failed: {}", e.what());
        }
        ++n;
        return !duo::app::shutdown_requested();
      });
    });
    // DDS happens here, at normal priority.
    std::thread publish_thread([&] {
      while (auto item = outbox.pop()) {
        try {
          if (item->sample) {
            joint_pub->publish(hb::app::to_joint_state(*item->sample, config));
            if (item->odometry) odom_pub->publish(hb::app::to_odometry(*item->sample, config));
          }
          if (item->status) {
            status_pub->publish(hb::app::to_bridge_status(*item->status, item->loop, config));
            duo::app::notify_watchdog();  // the loop and the publisher are alive
          }
        } catch (const std::exception& e) {
          log->error("publishing failed: {}", e.what());
        }
      }
    });
    duo::app::notify_ready();
    log->info("bridge for robot '{}' on {} at {} baud, {} Hz", robot, config.port, config.baud,
              config.cycle_rate);
    while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    duo::app::notify_stopping();
    loop.stop();
    loop_thread.join();
    outbox.close();
    publish_thread.join();
    if (outbox.dropped() > 0) log->warn("{} samples not published (publisher behind)", outbox.dropped());
    bridge.shutdown();
    log->info("stopped");
    return duo::app::kExitOk;
  });
}
