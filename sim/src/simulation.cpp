#include "duo/sim/simulation.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "duo/common/log.hpp"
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

}  // namespace

void SimulationOptions::validate(const SimParams& physics) const {
  config::validate(SimConfig{physics, rates, threads}, "simulation options");
  if (speed && !(*speed > 0.0 && std::isfinite(*speed))) {
    throw std::invalid_argument("speed must be a positive number");
  }
  if (duration && !(*duration > 0.0 && std::isfinite(*duration))) {
    throw std::invalid_argument("duration must be a positive number of seconds");
  }
}

Simulation::Simulation(const core::Scenario& scenario, double net_length, const SimParams& params,
                       const SimulationOptions& options, const RobotDescription& robot)
    : params_(params), options_(options), scenario_name_(scenario.name) {
  options_.validate(params_);
  const WorldSetup setup = setup_from_scenario(scenario, net_length, params_.objects);
  world_ = std::make_unique<World>(setup, params_, robot);
  clock_ = std::make_shared<SimClock>(options_.speed);
  if (options_.servos) {
    if (!options_.pty_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(options_.pty_dir, ec);
      if (ec) {
        throw std::runtime_error("--pty-dir " + options_.pty_dir.string() +
                                 " cannot be created: " + ec.message());
      }
    }
    for (Side side : kSides) {
      const auto link =
          options_.pty_dir.empty() ? std::filesystem::path() : options_.pty_dir / to_string(side);
      links_[index(side)] = std::make_unique<ServoLink>(
          side, clock_, ServoLinkOptions::of(world_->sim_robot(), link, options_.threads.servos));
    }
  }
  if (!options_.trace.empty()) {
    trace_ = std::make_unique<TraceWriter>(options_.trace, scenario_name_, *world_, setup.objects);
  }
}

Simulation::~Simulation() {
  clock_->release();  // a bus thread waiting out a return delay must not wait for us
  for (auto& link : links_) link.reset();
}

std::string Simulation::port(Side side) const {
  const auto& link = links_[index(side)];
  return link ? link->port() : std::string();
}

std::string Simulation::device(Side side) const {
  const auto& link = links_[index(side)];
  return link ? link->device() : std::string();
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

  while (!(last_step && world_->steps() >= last_step)) {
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
  if (stats.pacing_resets > 0) {
    log->warn("fell behind the asked speed {} times (re-anchored each time)", stats.pacing_resets);
  }
  return stats;
}

}  // namespace duo::sim
