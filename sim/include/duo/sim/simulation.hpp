#pragma once
// The whole simulator without DDS: the world built from a scenario, one emulated servo pair
// and one emulated LDS-01 per robot on pseudo-terminals, the simulated clock, pacing, the
// trace, and callbacks for what the program publishes (ground-truth poses, object states) at
// their rates.

#include <array>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "duo/core/scenario.hpp"
#include "duo/sim/pacer.hpp"
#include "duo/sim/params.hpp"
#include "duo/sim/world.hpp"

namespace duo::sim {

class LidarLink;
class ServoLink;
class SimClock;
class TraceWriter;

struct SimulationOptions {
  std::optional<double> speed{1.0};  // nullopt: --speed max
  std::filesystem::path pty_dir;     // a symlink per robot (<dir>/left, <dir>/right); empty: none
  std::filesystem::path trace;       // JSON lines at rates.trace; empty: none
  bool servos{true};                 // emulated servos on ptys (off: torques set by the caller)
  OutputRates rates;                 // the config's `rates:`
  ThreadPriorities threads;          // the config's `threads:` (real-time priorities)
  LidarParams lidar;                 // the config's `lidar:` (<dir>/<robot>-lidar when enabled)
  std::optional<double> duration;    // stop at this simulated time [s]
  //! Throws config::ConfigError for rates that break their rules with `physics` (the fields of
  //! SimConfig) and std::invalid_argument for a bad speed or duration.
  void validate(const SimParams& physics) const;
};

//! What the program does with the simulation's output; each runs on the simulation's thread.
struct SimulationOutputs {
  std::function<void(Side, const RobotState&, double sim_time)> pose;
  std::function<void(const std::vector<ObjectState>&, double sim_time)> objects;
};

struct RunStats {
  std::uint64_t steps{0};
  double sim_time{0.0};   // [s]
  double wall_time{0.0};  // [s]
  double real_time_factor() const { return wall_time > 0.0 ? sim_time / wall_time : 0.0; }
  std::uint64_t pacing_resets{0};  // times it fell too far behind and re-anchored
  std::uint64_t resets{0};         // world resets (Simulation::reset) during the run
};

//! The answer to a reset: done, or why not (one line).
struct ResetResult {
  bool ok{false};
  std::string message;
};

class Simulation {
 public:
  //! Builds the world of two `robot`s (default: the built-in TurtleBot3 Waffle Pi) and opens
  //! the ptys. Throws std::invalid_argument (a setup the world refuses, bad options),
  //! config::ConfigError (a parameter or rate out of its rule) or std::runtime_error (a pty, a
  //! link or the trace cannot be made).
  Simulation(const core::Scenario& scenario, double net_length, const SimParams& params,
             const SimulationOptions& options, const RobotDescription& robot = {});
  //! Releases the servos' clock, then closes the ptys and removes their links.
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  //! What `duo-bridge --port` opens for a robot (the link when there is one); empty without
  //! servos.
  std::string port(Side side) const;
  //! The pty's device (/dev/pts/N); empty without servos.
  std::string device(Side side) const;
  //! What `duo-localizer --port` opens for a robot's scanner (the link <pty-dir>/<robot>-lidar
  //! when there is one) and its pty's device; empty with lidar.enabled false.
  std::string lidar_port(Side side) const;
  std::string lidar_device(Side side) const;

  //! Steps until `keep_running` says no (checked every step) or `duration` is reached. A paced
  //! run puts the calling thread under threads.physics for the loop (normal scheduling again
  //! on return); an unpaced one (--speed max) never does, since it would spin at it.
  RunStats run(const std::function<bool()>& keep_running, const SimulationOutputs& outputs);

  //! Puts both robots (pose, velocities), the net and every object back where the scenario
  //! starts them, as a freshly built world, while the emulated servos and their ptys go on
  //! untouched: the bridges' serial lines, the servos' control tables (torque enable,
  //! operating mode, ...) and their Present Position (the wheels' angles continue, no encoder
  //! jump). Simulated time goes on too; the contact counts restart; the trace gets a reset
  //! line. Refused, with the reason, while any wheel is driven (ServoLink::driven; without
  //! servos: a non-zero wheel torque). `who` is for the log and the trace. Only from the
  //! thread that steps the simulation, never while run() runs elsewhere: use request_reset.
  ResetResult reset(const std::string& who);
  //! Thread-safe: builds the fresh world on the calling thread, hands it to run()'s loop,
  //! which does the reset between two physics steps (no other thread ever touches the world),
  //! and waits up to `timeout` for the answer. Refused when run() is not running.
  ResetResult request_reset(const std::string& who, std::chrono::milliseconds timeout);
  std::uint64_t resets() const { return resets_; }

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  ServoLink* servo_link(Side side) { return links_[index(side)].get(); }
  LidarLink* lidar_link(Side side) { return lidars_[index(side)].get(); }

 private:
  struct PendingReset;
  ResetResult reset_to(const std::string& who, World& fresh);
  void serve_pending_reset();
  void end_resets(const std::string& why);

  SimParams params_;
  SimulationOptions options_;
  std::string scenario_name_;
  WorldSetup setup_;        // what a reset rebuilds
  RobotDescription robot_;  // of both robots
  std::unique_ptr<World> world_;
  std::uint64_t resets_{0};
  std::mutex request_mutex_;  // one request_reset at a time
  std::mutex pending_mutex_;  // guards pending_ and accepting_
  std::shared_ptr<PendingReset> pending_;
  bool accepting_{false};  // run()'s loop is there to serve a request
  std::shared_ptr<SimClock> clock_;
  std::array<std::unique_ptr<ServoLink>, 2> links_;
  std::array<std::unique_ptr<LidarLink>, 2> lidars_;
  std::unique_ptr<TraceWriter> trace_;
};

}  // namespace duo::sim
