// duo-sim SCENARIO [--speed X|max] [--pty-dir DIR] [--net-length M] [--trace FILE]
//         [--duration S]
// The simulator as a program: the physics of tetherduo::sim, an emulated XM430 pair per robot
// on a pseudo-terminal for duo-bridge, and the ground truth on DDS (topics.md): each robot's
// /duo/<robot>/pose at 100 Hz and /duo/sim/objects at 10 Hz, both of simulated time.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "duo/core/scenario.hpp"
#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/sim/pacer.hpp"
#include "duo/sim/params.hpp"
#include "duo/sim/scenario_setup.hpp"
#include "duo/sim/simulation.hpp"

namespace {

using duo::sim::Side;

geometry_msgs::msg::PoseStamped to_pose_msg(const duo::sim::RobotState& s,
                                            const builtin_interfaces::msg::Time& stamp) {
  geometry_msgs::msg::PoseStamped msg;
  msg.header().stamp() = stamp;
  msg.header().frame_id("map");
  msg.pose().position().x(s.pose.x);
  msg.pose().position().y(s.pose.y);
  msg.pose().position().z(0.0);
  msg.pose().orientation().z(std::sin(s.pose.phi / 2));
  msg.pose().orientation().w(std::cos(s.pose.phi / 2));
  return msg;
}

duo_msgs::msg::ObjectStates to_objects_msg(const std::vector<duo::sim::ObjectState>& objects,
                                           const builtin_interfaces::msg::Time& stamp) {
  duo_msgs::msg::ObjectStates msg;
  msg.stamp() = stamp;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    duo_msgs::msg::ObjectState o;
    o.id(static_cast<uint32_t>(i));
    o.x(objects[i].position.x());
    o.y(objects[i].position.y());
    o.in_net(objects[i].in_net);
    msg.objects().push_back(o);
  }
  return msg;
}

struct ProgramConfig {
  duo::sim::SimParams physics;
  double pose_rate{100.0};
  double objects_rate{10.0};
  double trace_rate{50.0};
};

ProgramConfig read_config(const std::string& file) {
  ProgramConfig c;
  auto doc = duo::config::load_section_file(file);
  auto physics = doc.section("physics");
  duo::sim::read_params(physics, c.physics);
  auto rates = doc.section("rates");
  rates.read("pose", c.pose_rate);
  rates.read("objects", c.objects_rate);
  rates.read("trace", c.trace_rate);
  rates.finish();
  doc.finish();
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"duo-sim: both robots, the net and the objects in physics, with emulated XM430 "
               "servos on pseudo-terminals",
               "duo-sim"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::string scenario_file;
  std::string speed_text = "1";
  std::string pty_dir;
  std::optional<double> net_length;
  std::string trace;
  std::optional<double> duration;
  app.add_option("SCENARIO", scenario_file, "the scenario file (scenario.md)")->required();
  app.add_option("--speed", speed_text,
                 "simulated seconds per wall second, or \"max\" (default 1: real time)");
  app.add_option("--pty-dir", pty_dir, "write a symlink per robot (DIR/left, DIR/right) to its pty");
  app.add_option("--net-length", net_length,
                 "net length in metres (the plan's; needed when the scenario says auto)");
  app.add_option("--trace", trace, "write every body at 50 Hz to FILE (JSON lines)");
  app.add_option("--duration", duration, "stop after this many simulated seconds");

  return duo::app::run(app, argc, argv, common, [&]() -> int {
    auto log = duo::log::get("sim");
    duo::app::install_signal_handlers();
    const ProgramConfig config = read_config(common.config);

    duo::core::Scenario scenario;
    try {
      scenario = duo::core::load_scenario(scenario_file);
    } catch (const duo::core::ScenarioError& e) {
      std::cerr << e.what() << "\n";  // the reader's one line (scenario.md)
      return duo::app::kExitBadInput;
    }
    duo::sim::SimulationOptions options;
    options.speed = duo::sim::parse_speed(speed_text);
    options.pty_dir = pty_dir;
    options.trace = trace;
    options.pose_rate = config.pose_rate;
    options.objects_rate = config.objects_rate;
    options.trace_rate = config.trace_rate;
    options.duration = duration;
    const double length = duo::sim::choose_net_length(scenario, net_length);
    if (!trace.empty()) {
      const auto parent = std::filesystem::absolute(trace).parent_path();
      if (!std::filesystem::is_directory(parent)) {
        throw std::invalid_argument("--trace " + trace + ": the directory " + parent.string() +
                                    " does not exist");
      }
    }

    duo::services::Node node("sim", "/duo", duo::app::resolve_domain(common.domain));
    auto qos = duo::services::QosProfile::sensor();
    std::array<std::shared_ptr<duo::services::Publisher<geometry_msgs::msg::PoseStamped>>, 2>
        pose_pubs{node.create_publisher<geometry_msgs::msg::PoseStamped>("left/pose", qos),
                  node.create_publisher<geometry_msgs::msg::PoseStamped>("right/pose", qos)};
    auto objects_pub = node.create_publisher<duo_msgs::msg::ObjectStates>("/duo/sim/objects", qos);

    duo::sim::Simulation sim(scenario, length, config.physics, options);
    for (Side side : duo::sim::kSides) {
      // The program's output contract (docs/simulator.md): one line per robot, then "ready".
      std::cout << "pty " << duo::sim::to_string(side) << " " << sim.device(side);
      if (!pty_dir.empty()) std::cout << " " << sim.port(side);
      std::cout << "\n";
    }
    std::cout << "ready" << std::endl;
    log->info("{}: net {:.3f} m in {} links, {} objects, speed {}", scenario.name, length,
              sim.world().net_links(), scenario.objects.size(), speed_text);
    duo::app::notify_ready();

    // Stamps: the wall clock at the start plus simulated time (real time at --speed 1).
    const double epoch = duo::services::to_seconds(duo::services::now_stamp());
    duo::sim::SimulationOutputs outputs;
    outputs.pose = [&](Side side, const duo::sim::RobotState& s, double t) {
      pose_pubs[duo::sim::index(side)]->publish(
          to_pose_msg(s, duo::services::stamp_from_seconds(epoch + t)));
    };
    outputs.objects = [&](const std::vector<duo::sim::ObjectState>& objects, double t) {
      objects_pub->publish(to_objects_msg(objects, duo::services::stamp_from_seconds(epoch + t)));
    };
    const duo::sim::RunStats stats =
        sim.run([] { return !duo::app::shutdown_requested(); }, outputs);
    duo::app::notify_stopping();

    const duo::sim::ContactCounts c = sim.world().contacts();
    nlohmann::json summary = {
        {"sim_time", stats.sim_time},
        {"wall_time", stats.wall_time},
        {"real_time_factor", stats.real_time_factor()},
        {"contacts",
         {{"robot_robot", c.robot_robot},
          {"robot_obstacle", c.robot_obstacle},
          {"robot_object", c.robot_object}}}};
    std::cout << "summary " << summary.dump() << std::endl;
    log->info("stopped after {:.2f} s simulated in {:.2f} s ({:.1f}x real time)", stats.sim_time,
              stats.wall_time, stats.real_time_factor());
    return duo::app::kExitOk;
  });
}
