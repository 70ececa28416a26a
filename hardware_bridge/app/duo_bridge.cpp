// duo-bridge: one robot's two wheels on DDS. Subscribes /duo/<robot>/wheel_torque and
// /duo/stop; publishes joint_states (500 Hz), odom (100 Hz), bridge_status (10 Hz, and at
// once when the stop engages or releases) and, on /duo/stop, the relay of its latched stop.
// Everything that is not DDS lives in tetherduo::hardware_bridge (see docs/hardware_bridge.md).

#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include "bridge_messages.hpp"
#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/common/rate_loop.hpp"
#include "duo/common/relay_worker.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/hardware_bridge/bridge.hpp"
#include "duo/hardware_bridge/realtime.hpp"
#include "duo/services/clock_sync.hpp"
#include "duo/services/node.hpp"
#include "duo/services/stop_message.hpp"
#include "outbox.hpp"

namespace {

namespace hb = duo::hardware_bridge;
using duo::services::QosProfile;

struct Options {
  duo::app::CommonOptions common;
  std::string robot;
  // Unset unless given: a given value, even "" or 0, is checked like the config file's.
  std::optional<std::string> port;
  std::optional<int> baud;
  std::string robot_description;
};

void add_options(CLI::App& cli, Options& o) {
  duo::app::add_common_options(cli, o.common);
  duo::app::add_robot_description_option(cli, o.robot_description);
  cli.add_option("--robot", o.robot, "which robot: its topics live under /duo/<robot>")
      ->required()
      ->check(CLI::IsMember({"left", "right"}));
  cli.add_option("--port", o.port, "serial device of the Dynamixel bus (default: the config's)");
  cli.add_option("--baud", o.baud, "bus baud rate (default: the config's, 1000000)");
}

//! The effective configuration: the bridge's (defaults <- --config <- flags) and the robot's.
struct Setup {
  hb::BridgeConfig config;
  duo::RobotDescription robot;
};

//! Reads and checks everything before anything starts. A refusal is a ConfigError (one line,
//! exit 2) naming the file, or "command line" for a flag, and the key.
Setup load_setup(const Options& o) {
  Setup s;
  s.config = hb::load_bridge_config(o.common.config);
  s.config.robot = o.robot;
  if (o.port) s.config.port = *o.port;
  if (o.baud) s.config.baud = *o.baud;
  duo::config::validate(s.config, "command line", "bridge");
  s.robot = duo::load_robot_description(o.robot_description);
  // The XM430 driver's own limits on the robot (its Current Limit range), named by file.
  (void)hb::driver_config(
      s.config, s.robot,
      o.robot_description.empty() ? "built-in robot description" : o.robot_description);
  return s;
}

std::string effective_yaml(const Setup& s) {
  return "# --robot " + s.config.robot + ": topics under /duo/" + s.config.robot + "\n" +
         duo::config::to_yaml(s.config, "bridge") + duo::config::to_yaml(s.robot, "robot");
}

struct Publishers {
  std::shared_ptr<duo::services::Publisher<sensor_msgs::msg::JointState>> joints;
  std::shared_ptr<duo::services::Publisher<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::BridgeStatus>> status;
  //! Transient local, keep last 1: the bridge's last word on the stop, for newcomers.
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::Stop>> stop_relay;
};

Publishers advertise(duo::services::Node& node) {
  return {
      node.create_publisher<sensor_msgs::msg::JointState>("joint_states", QosProfile::sensor()),
      node.create_publisher<nav_msgs::msg::Odometry>("odom", QosProfile::sensor()),
      node.create_publisher<duo_msgs::msg::BridgeStatus>("bridge_status", QosProfile::reliable()),
      node.create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::latched(1))};
}

struct Subscriptions {
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::WheelTorque>> torque;
  //! Two readers on /duo/stop feeding the one latch (docs/control.md, "The latched stop"): a
  //! volatile one, which matches every writer (`ros2 topic pub` too), and a transient-local
  //! one, which at start receives the last word of every live holder and of `duo stop`.
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::Stop>> stop;
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::Stop>> stop_latched;
};

Subscriptions subscribe(duo::services::Node& node, hb::Bridge& bridge, const Publishers& pub) {
  auto refused = std::make_shared<std::atomic<std::uint64_t>>(0);
  auto on_torque = [&bridge, refused](const duo_msgs::msg::WheelTorque& m) {
    if (!bridge.command(m.left(), m.right(), std::chrono::steady_clock::now()) &&
        refused->fetch_add(1) % 100 == 0) {
      duo::log::get("bridge")->warn("refused a non-finite wheel_torque (seq {}): left {} right {}",
                                    m.seq(), m.left(), m.right());
    }
  };
  // The relay goes out from a thread of its own (RelayWorker: not from this DDS callback),
  // and it is the latch's relay at that moment: the last word is always the newest.
  auto relays = std::make_shared<duo::common::RelayWorker>([&bridge, &pub] {
    if (const auto relay = bridge.stop_relay()) {
      pub.stop_relay->publish(duo::services::to_stop_message(*relay));
    }
  });
  auto on_stop = [&bridge, relays](const duo_msgs::msg::Stop& m) {
    if (bridge.stop(duo::services::to_stop_command(m))) relays->changed();
  };
  return {
      node.create_subscription<duo_msgs::msg::WheelTorque>("wheel_torque", QosProfile::reliable(),
                                                           on_torque),
      node.create_subscription<duo_msgs::msg::Stop>("/duo/stop", QosProfile::reliable(10), on_stop),
      node.create_subscription<duo_msgs::msg::Stop>("/duo/stop", QosProfile::latched(10), on_stop)};
}

std::chrono::nanoseconds cycle_period(const hb::BridgeConfig& config) {
  return std::chrono::nanoseconds(std::llround(1e9 / config.cycle_rate));
}

//! The 500 Hz cycle, under SCHED_FIFO when allowed. It never calls DDS: its samples go
//! through the outbox to the publishing thread.
std::thread start_cycle(hb::Bridge& bridge, duo::common::RateLoop& loop, hb::app::Outbox& outbox) {
  return std::thread([&bridge, &loop, &outbox] {
    auto log = duo::log::get("bridge");
    const auto& config = bridge.config();
    if (const auto why = hb::set_realtime_priority(config.realtime_priority); !why.empty()) {
      log->warn(
          "cycle thread stays at normal priority (SCHED_FIFO {} refused: {}): expect "
          "millisecond jitter on a loaded machine",
          config.realtime_priority, why);
    }
    const auto odom_every = std::max<long>(1, std::lround(config.cycle_rate / config.odom_rate));
    const auto status_every =
        std::max<long>(1, std::lround(config.cycle_rate / config.status_rate));
    long n = 0;
    bool stop_shown = false;  // stop_engaged in the last status published
    loop.run([&](auto now) {
      try {
        hb::app::OutboxItem item;
        item.sample = bridge.step(now);
        item.odometry = item.sample && n % odom_every == 0;
        // A stop engaged or released is told at once, not at the next 10 Hz status.
        if (n % status_every == 0 || bridge.stop_applied() != stop_shown) {
          stop_shown = bridge.stop_applied();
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
}

void publish(const hb::app::OutboxItem& item, const Publishers& pub, const hb::Bridge& bridge) {
  if (item.sample) {
    pub.joints->publish(hb::app::to_joint_state(*item.sample, bridge.driver_config()));
    if (item.odometry) pub.odom->publish(hb::app::to_odometry(*item.sample, bridge.config()));
  }
  if (item.status) {
    pub.status->publish(hb::app::to_bridge_status(*item.status, item.loop, bridge));
    duo::app::notify_watchdog();  // the loop and the publisher are alive
  }
}

//! DDS happens here, at normal priority, until the outbox is closed.
std::thread start_publishing(hb::app::Outbox& outbox, const Publishers& pub,
                             const hb::Bridge& bridge) {
  return std::thread([&outbox, &pub, &bridge] {
    while (auto item = outbox.pop()) {
      try {
        publish(*item, pub, bridge);
      } catch (const std::exception& e) {
        duo::log::get("bridge")->error("publishing failed: {}", e.what());
      }
    }
  });
}

int run_bridge(const Options& o, const Setup& s) {
  auto log = duo::log::get("bridge");
  duo::app::install_signal_handlers();
  duo::services::Node node("bridge", "/duo/" + s.config.robot,
                           duo::app::resolve_domain(o.common.domain));
  const Publishers pub = advertise(node);
  const duo::services::ClockServer clock(node);  // ~/clock: the mission preflight's offset
  hb::Bridge bridge(s.config, s.robot);
  const Subscriptions subs = subscribe(node, bridge, pub);
  duo::common::RateLoop loop(cycle_period(s.config));
  hb::app::Outbox outbox;
  std::thread cycle = start_cycle(bridge, loop, outbox);
  std::thread publishing = start_publishing(outbox, pub, bridge);
  duo::app::notify_ready();
  log->info("bridge for robot '{}' ({}) on {} at {} baud, {} Hz", s.config.robot, s.robot.model,
            s.config.port, s.config.baud, s.config.cycle_rate);
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
  }
  duo::app::notify_stopping();
  loop.stop();
  cycle.join();
  outbox.close();
  publishing.join();
  if (outbox.dropped() > 0) {
    log->warn("{} samples not published (publisher behind)", outbox.dropped());
  }
  bridge.shutdown();
  log->info("stopped");
  return duo::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Dynamixel XM430 wheel bridge: torque commands in, wheel states out", "duo-bridge"};
  Options options;
  add_options(cli, options);
  return duo::app::run(cli, argc, argv, options.common, [&] {
    const Setup setup = load_setup(options);
    duo::app::set_default_identity("bridge-" + setup.config.robot);
    if (duo::app::print_config(cli, options.common, effective_yaml(setup))) {
      return duo::app::kExitOk;
    }
    return run_bridge(options, setup);
  });
}
