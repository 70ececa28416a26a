// Real-time factor of the simulator: two robots, a 15-link net and the 13 objects of
// scenarios/paper-sim.yaml, on one thread (Box2D is single-threaded). Prints a table.
//
//   build-*/bin/bench_sim_realtime [SECONDS_SIMULATED]   (default 20)
//   pin it to one core with: taskset -c 1 build-*/bin/bench_sim_realtime

#include <spdlog/fmt/fmt.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>

#include "duo/core/scenario.hpp"
#include "duo/sim/scenario_setup.hpp"
#include "duo/sim/simulation.hpp"
#include "duo/sim/world.hpp"

namespace {

using duo::sim::Side;
using Clock = std::chrono::steady_clock;

// Holds both robots at `v` forward (a P loop on wheel speed, the controller's stand-in).
void drive(duo::sim::World& world, double v) {
  for (Side side : duo::sim::kSides) {
    const double tau = 20.0 * (v - world.robot(side).v) * 0.033;
    world.set_wheel_torques(side, tau, tau);
  }
}

struct Row {
  std::string name;
  double sim_s, wall_s;
  int in_net;
};

Row run_world(const std::string& name, const duo::core::Scenario& scenario, double seconds,
              double v) {
  duo::sim::SimParams params;
  duo::sim::World world(duo::sim::setup_from_scenario(scenario, 1.5, params.objects), params);
  const auto steps = static_cast<long>(seconds / params.step);
  const auto t0 = Clock::now();
  for (long i = 0; i < steps; ++i) {
    if (v != 0.0) drive(world, v);
    world.step();
    if (i % 100 == 0) world.objects();  // the 10 Hz object states (with the in-net test)
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  int in_net = 0;
  for (const auto& o : world.objects()) in_net += o.in_net ? 1 : 0;
  return {name, world.time(), wall, in_net};
}

Row run_simulation(const duo::core::Scenario& scenario, double seconds) {
  duo::sim::SimulationOptions options;
  options.speed = std::nullopt;  // --speed max
  options.duration = seconds;
  duo::sim::Simulation sim(scenario, 1.5, duo::sim::SimParams{}, options);
  const auto stats = sim.run([] { return true; }, {});
  int in_net = 0;
  for (const auto& o : sim.world().objects()) in_net += o.in_net ? 1 : 0;
  return {"Simulation --speed max, servos on ptys (idle)", stats.sim_time, stats.wall_time, in_net};
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  if (!(seconds > 0.0)) {
    fmt::print(stderr, "error: bench_sim_realtime: SECONDS_SIMULATED must be positive\n");
    return 2;
  }
  const auto scenario =
      duo::core::load_scenario(std::string(DUO_SOURCE_DIR) + "/scenarios/paper-sim.yaml");
  const Row rows[] = {
      run_world("World, all at rest", scenario, seconds, 0.0),
      run_world("World, sweeping at 0.2 m/s", scenario, std::min(seconds, 15.0), 0.2),
      run_simulation(scenario, seconds),
  };
  fmt::print("paper-sim: 2 robots, 15-link net (1.5 m), {} objects, 1 kHz step, one thread\n\n",
             scenario.objects.size());
  fmt::print("| {:<46} | {:>7} | {:>7} | {:>8} | {:>8} | {:>6} |\n", "case", "sim s", "wall s",
             "us/step", "RTF", "in net");
  fmt::print("|{:-<48}|{:-<9}|{:-<9}|{:-<10}|{:-<10}|{:-<8}|\n", "", "", "", "", "", "");
  for (const Row& r : rows) {
    fmt::print("| {:<46} | {:>7.1f} | {:>7.3f} | {:>8.1f} | {:>7.1f}x | {:>6} |\n", r.name, r.sim_s,
               r.wall_s, r.wall_s / (r.sim_s / 0.001) * 1e6, r.sim_s / r.wall_s, r.in_net);
  }
  return 0;
}
