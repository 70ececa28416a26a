// duo-sim SCENARIO [--speed X|max] [--pty-dir DIR] [--net-length M] [--trace FILE]
//         [--duration S] [--no-pose] [--config FILE] [--robot-description FILE] [--print-config]
// The simulator as a program: the physics of tetherduo::sim, an emulated XM430 pair per robot
// on a pseudo-terminal for duo-bridge, an emulated LDS-01 per robot on another for
// duo-localizer, and the ground truth on DDS (topics.md): each robot's /duo/sim/<robot>/pose
// and (unless --no-pose: the localisers publish it) /duo/<robot>/pose at 100 Hz, and
// /duo/sim/objects at 10 Hz, all of simulated time. It serves
// /duo/sim/reset: the world back at the scenario's start, the servos running on.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/common/robot_description.hpp"
#include "duo/core/scenario.hpp"
#include "duo/services/node.hpp"
#include "duo/services/planar_orientation.hpp"
#include "duo/services/time.hpp"
#include "duo/sim/net_layout.hpp"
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
  msg.pose().orientation() = duo::services::orientation_of_yaw(s.pose.phi);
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

constexpr double kMaxDuration = 86400;  // [s] of simulated time: a day

//! The command line beyond the common options.
struct Args {
  std::string scenario_file;
  std::string speed_text = "1";
  std::string pty_dir;
  std::optional<double> net_length;
  std::string trace;
  std::optional<double> duration;
  std::string robot_description;
  bool no_pose{false};
};

void add_options(CLI::App& app, Args& args) {
  using duo::config::Rule;
  // Not CLI11-required: --print-config needs no scenario (main refuses its absence otherwise).
  // Its file is checked by the scenario reader, in the words of every program that reads one.
  app.add_option("SCENARIO", args.scenario_file, "the scenario file (scenario.md)");
  app.add_option("--speed", args.speed_text,
                 "simulated seconds per wall second in [0.01, 1000], or \"max\" (default 1: "
                 "real time)");
  app.add_option("--pty-dir", args.pty_dir,
                 "write a symlink per robot to each of its ptys (DIR/left, DIR/right for the "
                 "servos, DIR/left-lidar, DIR/right-lidar for the scanners; DIR is created)")
      ->check(duo::app::not_empty());
  // Its upper bound, the map's diagonal, is the scenario's: checked by choose_net_length.
  app.add_option("--net-length", args.net_length,
                 "net length in metres (the plan's; needed when the scenario says auto)")
      ->check(duo::app::number_in(Rule::positive(), "m"));
  app.add_option("--trace", args.trace, "write every body at 50 Hz to FILE (JSON lines)")
      ->check(duo::app::output_file());
  app.add_option("--duration", args.duration, "stop after this many simulated seconds")
      ->check(duo::app::number_in(Rule::above_up_to(0, kMaxDuration), "s"));
  app.add_flag("--no-pose", args.no_pose,
               "publish the ground truth only on /duo/sim/<robot>/pose, not on "
               "/duo/<robot>/pose (a duo-localizer per robot publishes that)");
  duo::app::add_robot_description_option(app, args.robot_description);
}

//! What the simulation runs with: the sim's config file and the robot description.
struct Inputs {
  duo::sim::SimConfig config;
  duo::RobotDescription robot;
};

//! Both files, each refused with its one line (config::ConfigError) before anything starts.
Inputs load_inputs(const duo::app::CommonOptions& common, const Args& args) {
  Inputs in;
  in.config = duo::config::read_file<duo::sim::SimConfig>(common.config);
  in.robot = duo::load_robot_description(args.robot_description);
  return in;
}

std::string effective_config(const Inputs& in) {
  return duo::config::to_yaml(in.config) + duo::config::to_yaml(in.robot, "robot");
}

duo::sim::SimulationOptions make_options(const Args& args, const duo::sim::SimConfig& config) {
  duo::sim::SimulationOptions options;
  options.speed = duo::sim::parse_speed(args.speed_text);
  options.pty_dir = args.pty_dir;
  options.trace = args.trace;
  options.rates = config.rates;
  options.threads = config.threads;
  options.lidar = config.lidar;
  options.duration = args.duration;
  return options;
}

//! The topics of topics.md, stamped with the wall clock at the start plus simulated time (real
//! time at --speed 1).
class Publishers {
 public:
  //! `robot_pose`: also each robot's /duo/<robot>/pose (the truth stands in for a localiser).
  Publishers(duo::services::Node& node, bool robot_pose)
      : truth_{node.create_publisher<geometry_msgs::msg::PoseStamped>("/duo/sim/left/pose", qos()),
               node.create_publisher<geometry_msgs::msg::PoseStamped>("/duo/sim/right/pose",
                                                                      qos())},
        objects_(node.create_publisher<duo_msgs::msg::ObjectStates>("/duo/sim/objects", qos())) {
    if (robot_pose) {
      pose_ = {node.create_publisher<geometry_msgs::msg::PoseStamped>("left/pose", qos()),
               node.create_publisher<geometry_msgs::msg::PoseStamped>("right/pose", qos())};
    }
  }

  duo::sim::SimulationOutputs outputs() {
    const double epoch = duo::services::to_seconds(duo::services::now_stamp());
    duo::sim::SimulationOutputs out;
    out.pose = [this, epoch](Side side, const duo::sim::RobotState& s, double t) {
      const auto msg = to_pose_msg(s, duo::services::stamp_from_seconds(epoch + t));
      truth_[duo::sim::index(side)]->publish(msg);
      if (const auto& robot = pose_[duo::sim::index(side)]) robot->publish(msg);
    };
    out.objects = [this, epoch](const std::vector<duo::sim::ObjectState>& objects, double t) {
      objects_->publish(to_objects_msg(objects, duo::services::stamp_from_seconds(epoch + t)));
    };
    return out;
  }

 private:
  static duo::services::QosProfile qos() { return duo::services::QosProfile::sensor(); }
  using PosePublisher = duo::services::Publisher<geometry_msgs::msg::PoseStamped>;
  std::array<std::shared_ptr<PosePublisher>, 2> truth_;  // /duo/sim/<robot>/pose
  std::array<std::shared_ptr<PosePublisher>, 2> pose_;   // /duo/<robot>/pose; null: --no-pose
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::ObjectStates>> objects_;
};

//! /duo/sim/reset (topics.md): each request handed to the simulation's loop, which resets
//! between two physics steps; the reply says done or why not.
class ResetService {
 public:
  using Request = duo_msgs::srv::SimReset_Request;
  using Response = duo_msgs::srv::SimReset_Response;
  using Server = duo::services::ServiceServer<Request, Response>;

  ResetService(duo::services::Node& node, duo::sim::Simulation& sim) : sim_(sim) {
    // Held while the server is created: a request that arrives meanwhile waits for `server_`.
    std::unique_lock creating(mutex_);
    server_ = node.create_service<Request, Response>(
        "/duo/sim/reset",
        [this](const duo::services::RequestHandle& h, const Request& req) { on_request(h, req); });
  }
  ~ResetService() {
    std::lock_guard lock(mutex_);
    server_->flush(std::chrono::seconds(1));  // the last replies reach their clients first
  }

 private:
  // On the server's thread: waits (bounded) for the loop to do it; the fresh world is built here.
  void on_request(const duo::services::RequestHandle& h, const Request& req) {
    const auto result = sim_.request_reset(req.who(), std::chrono::seconds(5));
    if (!result.ok) {
      duo::log::get("sim")->warn("reset asked by {} refused: {}",
                                 duo::input::printable(req.who(), 120), result.message);
    }
    Response reply;
    reply.ok(result.ok);
    reply.message(result.message);
    std::lock_guard lock(mutex_);
    server_->reply(h, reply);
  }

  duo::sim::Simulation& sim_;
  std::mutex mutex_;
  std::shared_ptr<Server> server_;
};

//! The program's output contract (docs/simulator.md): a "pty" line per robot, a "lidar" line
//! per robot when the scanners are on, then "ready".
void announce_ptys(const duo::sim::Simulation& sim, const Args& args) {
  for (Side side : duo::sim::kSides) {
    std::cout << "pty " << duo::sim::to_string(side) << " " << sim.device(side);
    if (!args.pty_dir.empty()) std::cout << " " << sim.port(side);
    std::cout << "\n";
  }
  for (Side side : duo::sim::kSides) {
    if (sim.lidar_device(side).empty()) continue;
    std::cout << "lidar " << duo::sim::to_string(side) << " " << sim.lidar_device(side);
    if (!args.pty_dir.empty()) std::cout << " " << sim.lidar_port(side);
    std::cout << "\n";
  }
  std::cout << "ready" << std::endl;
}

void print_summary(const duo::sim::Simulation& sim, const duo::sim::RunStats& stats) {
  const duo::sim::ContactCounts c = sim.world().contacts();
  nlohmann::json summary = {{"sim_time", stats.sim_time},
                            {"wall_time", stats.wall_time},
                            {"real_time_factor", stats.real_time_factor()},
                            {"contacts",  // since the start or the last reset
                             {{"robot_robot", c.robot_robot},
                              {"robot_obstacle", c.robot_obstacle},
                              {"robot_object", c.robot_object}}},
                            {"resets", sim.resets()}};
  std::cout << "summary " << summary.dump() << std::endl;
}

//! Runs the simulation until SIGINT/SIGTERM or --duration.
int simulate(const duo::app::CommonOptions& common, const Args& args, const Inputs& in,
             const duo::core::Scenario& scenario) {
  auto log = duo::log::get("sim");
  const duo::sim::SimulationOptions options = make_options(args, in.config);
  const double length = duo::sim::choose_net_length(scenario, args.net_length);
  (void)duo::sim::net_link_count(length, in.config.physics.net.link_length);  // bounded, or refused
  log->info("{}: building the world ({} x {} map cells, net {:.3f} m)", scenario.name,
            scenario.grid.width(), scenario.grid.height(), length);
  duo::services::Node node("sim", "/duo", duo::app::resolve_domain(common.domain));
  Publishers publishers(node, !args.no_pose);
  duo::sim::Simulation sim(scenario, length, in.config.physics, options, in.robot);
  const auto reset_service = std::make_unique<ResetService>(node, sim);  // gone before `sim`
  // From here on a signal ends the run loop, which polls for it; until here (reading, the
  // world's set-up, DDS) a signal ends the program at once, as no loop would see the flag.
  duo::app::install_signal_handlers();
  announce_ptys(sim, args);
  log->info("{}: net {:.3f} m in {} links, {} objects, speed {}, robot {}", scenario.name, length,
            sim.world().net_links(), scenario.objects.size(), args.speed_text, in.robot.model);
  duo::app::notify_ready();
  const duo::sim::RunStats stats =
      sim.run([] { return !duo::app::shutdown_requested(); }, publishers.outputs());
  duo::app::notify_stopping();
  print_summary(sim, stats);
  log->info("stopped after {:.2f} s simulated in {:.2f} s ({:.1f}x real time)", stats.sim_time,
            stats.wall_time, stats.real_time_factor());
  return duo::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "duo-sim: both robots, the net and the objects in physics, with emulated XM430 "
      "servos on pseudo-terminals",
      "duo-sim"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  Args args;
  add_options(app, args);
  return duo::app::run(app, argc, argv, common, [&]() -> int {
    const Inputs in = load_inputs(common, args);
    duo::app::set_default_identity("sim");
    if (duo::app::print_config(app, common, effective_config(in))) return duo::app::kExitOk;
    if (args.scenario_file.empty()) {
      throw std::invalid_argument("duo-sim: SCENARIO is required (the scenario file to run)");
    }
    duo::core::Scenario scenario;
    try {
      scenario = duo::core::load_scenario(args.scenario_file, in.robot);
    } catch (const duo::core::ScenarioError& e) {
      std::cerr << duo::app::error_line(e.what()) << "\n";  // the reader's one line
      return duo::app::kExitBadInput;
    }
    return simulate(common, args, in, scenario);
  });
}
