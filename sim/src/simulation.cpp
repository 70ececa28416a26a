#include "duo/sim/simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <future>
#include <stdexcept>

#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/sim/lidar_link.hpp"
#include "duo/sim/realtime_threads.hpp"
#include "duo/sim/scenario_setup.hpp"
#include "duo/sim/servo_link.hpp"
#include "duo/sim/sim_clock.hpp"
#include "duo/sim/trace.hpp"

namespace duo::sim {
namespace {

// Steps between two outputs at `rate` Hz of simulated time.
std::uint64_t every(double rate, double step) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (rate * step))));
}

Side other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

}  // namespace

//! A request_reset handed to the loop: the fresh world, built by the requester.
struct Simulation::PendingReset {
  std::string who;
  std::unique_ptr<World> fresh;
  std::promise<ResetResult> done;
};

void SimulationOptions::validate(const SimParams& physics) const {
  config::validate(SimConfig{physics, rates, threads, lidar}, "simulation options");
  if (speed && !(*speed > 0.0 && std::isfinite(*speed))) {
    throw std::invalid_argument("speed must be a positive number");
  }
  if (duration && !(*duration > 0.0 && std::isfinite(*duration))) {
    throw std::invalid_argument("duration must be a positive number of seconds");
  }
}

Simulation::Simulation(const core::Scenario& scenario, double net_length, const SimParams& params,
                       const SimulationOptions& options, const RobotDescription& robot)
    : params_(params), options_(options), scenario_name_(scenario.name), robot_(robot) {
  options_.validate(params_);
  setup_ = setup_from_scenario(scenario, net_length, params_.objects);
  world_ = std::make_unique<World>(setup_, params_, robot_);
  clock_ = std::make_shared<SimClock>(options_.speed);
  if ((options_.servos || options_.lidar.enabled) && !options_.pty_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options_.pty_dir, ec);
    if (ec) {
      throw std::runtime_error("--pty-dir " + options_.pty_dir.string() +
                               " cannot be created: " + ec.message());
    }
  }
  if (options_.servos) {
    for (Side side : kSides) {
      const auto link =
          options_.pty_dir.empty() ? std::filesystem::path() : options_.pty_dir / to_string(side);
      links_[index(side)] = std::make_unique<ServoLink>(
          side, clock_, ServoLinkOptions::of(world_->sim_robot(), link, options_.threads.servos));
    }
  }
  if (options_.lidar.enabled) {
    for (Side side : kSides) {
      const auto link = options_.pty_dir.empty()
                            ? std::filesystem::path()
                            : options_.pty_dir / (std::string(to_string(side)) + "-lidar");
      lidars_[index(side)] = std::make_unique<LidarLink>(
          side, setup_.grid, LidarLinkOptions::of(options_.lidar, robot_, link));
    }
  }
  if (!options_.trace.empty()) {
    trace_ = std::make_unique<TraceWriter>(options_.trace, scenario_name_, *world_, setup_.objects);
  }
}

Simulation::~Simulation() {
  clock_->release();  // a bus thread waiting out a return delay must not wait for us
  for (auto& link : links_) link.reset();
  for (auto& lidar : lidars_) lidar.reset();
}

std::string Simulation::port(Side side) const {
  const auto& link = links_[index(side)];
  return link ? link->port() : std::string();
}

std::string Simulation::device(Side side) const {
  const auto& link = links_[index(side)];
  return link ? link->device() : std::string();
}

std::string Simulation::lidar_port(Side side) const {
  const auto& lidar = lidars_[index(side)];
  return lidar ? lidar->port() : std::string();
}

std::string Simulation::lidar_device(Side side) const {
  const auto& lidar = lidars_[index(side)];
  return lidar ? lidar->device() : std::string();
}

ResetResult Simulation::reset(const std::string& who) {
  World fresh(setup_, params_, robot_);
  return reset_to(who, fresh);
}

ResetResult Simulation::reset_to(const std::string& who, World& fresh) {
  const std::string by = input::printable(who, 120);  // from the network: shown, never trusted
  const auto now = clock_->now();
  for (auto& link : links_) {
    if (!link) continue;
    if (auto why = link->driven(now)) {
      return {false, *why + "; stop the mission first (duo stop, duo mission abort)"};
    }
  }
  if (!options_.servos) {
    for (Side side : kSides) {
      const RobotState s = world_->robot(side);
      if (s.wheels[0].torque != 0.0 || s.wheels[1].torque != 0.0) {
        return {false, fmt::format("the {} robot's wheels are driven ({:.4f}, {:.4f} N m)",
                                   to_string(side), s.wheels[0].torque, s.wheels[1].torque)};
      }
    }
  }
  world_->restart_as(fresh);
  // The servos see the wheels at rest at once (their angles went on).
  for (auto& link : links_) {
    if (link) link->report_wheels(*world_);
  }
  ++resets_;
  if (trace_) {
    trace_->write_reset(*world_, by, resets_);
    trace_->write(*world_);  // the new run's first sample: its start
  }
  const std::string message =
      fmt::format("{}: robots, net and {} objects back at the start (reset {} at t = {:.3f} s)",
                  scenario_name_, setup_.objects.size(), resets_, world_->time());
  log::get("sim")->info("{}, asked by {}", message, by);
  return {true, message};
}

ResetResult Simulation::request_reset(const std::string& who, std::chrono::milliseconds timeout) {
  std::lock_guard one_at_a_time(request_mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto request = std::make_shared<PendingReset>();
  request->who = who;
  // Built here, so the physics thread only swaps it in: a large map takes a while to build.
  request->fresh = std::make_unique<World>(setup_, params_, robot_);
  auto answer = request->done.get_future();
  {
    std::lock_guard lock(pending_mutex_);
    if (!accepting_) return {false, "the simulation is not running"};
    pending_ = request;
  }
  if (answer.wait_until(deadline) != std::future_status::ready) {
    std::lock_guard lock(pending_mutex_);
    if (pending_ == request) {  // not taken yet: withdrawn
      pending_.reset();
      return {false,
              fmt::format("the physics loop did not take the reset within {} ms", timeout.count())};
    }
    // Taken: it is being done between two steps, and its answer comes at once.
  }
  ResetResult result = answer.get();
  request->fresh.reset();  // the old bodies: freed here, not on the physics thread
  return result;
}

void Simulation::serve_pending_reset() {
  std::shared_ptr<PendingReset> request;
  {
    std::lock_guard lock(pending_mutex_);
    request = std::move(pending_);
    pending_.reset();
  }
  if (!request) return;
  try {
    request->done.set_value(reset_to(request->who, *request->fresh));
  } catch (const std::exception& e) {  // the trace could not be written: the run ends
    request->done.set_value({false, std::string("the reset failed: ") + e.what()});
    throw;
  }
}

void Simulation::end_resets(const std::string& why) {
  std::lock_guard lock(pending_mutex_);
  accepting_ = false;
  if (pending_) {
    pending_->done.set_value({false, why});
    pending_.reset();
  }
}

RunStats Simulation::run(const std::function<bool()>& keep_running,
                         const SimulationOutputs& outputs) {
  auto log = log::get("sim");
  const double dt = params_.step;
  const std::uint64_t pose_every = every(options_.rates.pose, dt);
  const std::uint64_t objects_every = every(options_.rates.objects, dt);
  const std::uint64_t trace_every = every(options_.rates.trace, dt);
  const std::uint64_t last_step =
      options_.duration ? static_cast<std::uint64_t>(std::llround(*options_.duration / dt)) : 0;

  Pacer pacer(options_.speed);
  // Paced, the loop sleeps between steps, so real-time priority costs nobody else anything and
  // keeps each step on time beside busy processes.
  struct Realtime {
    bool on;
    ~Realtime() {
      if (on) leave_realtime();  // also when a trace write throws
    }
  } realtime{options_.speed && enter_realtime(options_.threads.physics, "physics")};
  const auto wall_start = Pacer::Clock::now();
  const std::uint64_t first_step = world_->steps();
  pacer.start(world_->time(), wall_start);
  const auto stop = [&] { return !keep_running(); };
  if (trace_ && world_->steps() == 0) trace_->write(*world_);
  const std::uint64_t first_reset = resets_;
  {
    std::lock_guard lock(pending_mutex_);
    accepting_ = true;
  }
  // However the loop ends (also by a throw), a reset still waiting is answered.
  struct EndResets {
    Simulation& sim;
    ~EndResets() { sim.end_resets("the simulation stopped"); }
  } end_resets_guard{*this};

  while (!(last_step && world_->steps() >= last_step)) {
    serve_pending_reset();  // between two steps, on this thread: nobody else touches the world
    const double next_time = double(world_->steps() + 1) * dt;
    if (!pacer.wait_until_due(next_time, stop)) break;
    for (auto& link : links_) {
      if (link) link->apply_torques(*world_);
    }
    world_->step();
    for (auto& link : links_) {
      if (link) link->report_wheels(*world_);
    }
    const std::uint64_t n = world_->steps();
    clock_->set(std::chrono::nanoseconds(std::llround(world_->time() * 1e9)));
    for (auto& lidar : lidars_) {
      if (!lidar) continue;
      const Side side = lidar->side();
      lidar->step(world_->time(), world_->robot(side).pose, world_->robot(other(side)).pose);
    }
    if (n % pose_every == 0 && outputs.pose) {
      for (Side side : kSides) outputs.pose(side, world_->robot(side), world_->time());
    }
    if (n % objects_every == 0 && outputs.objects)
      outputs.objects(world_->objects(), world_->time());
    if (trace_ && n % trace_every == 0) trace_->write(*world_);
  }
  if (trace_) trace_->flush();

  RunStats stats;
  stats.steps = world_->steps() - first_step;
  stats.sim_time = double(stats.steps) * dt;
  stats.wall_time = std::chrono::duration<double>(Pacer::Clock::now() - wall_start).count();
  stats.pacing_resets = pacer.resets();
  stats.resets = resets_ - first_reset;
  if (stats.pacing_resets > 0) {
    log->warn("fell behind the asked speed {} times (re-anchored each time)", stats.pacing_resets);
  }
  return stats;
}

}  // namespace duo::sim
