#include "duo/sim/scenario_setup.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "duo/common/input.hpp"

namespace duo::sim {

double choose_net_length(const core::Scenario& scenario, std::optional<double> override_length) {
  const std::optional<double> length = override_length ? override_length : scenario.net.length;
  if (!length) {
    throw std::invalid_argument(scenario.name +
                                ": net.length is auto; give the plan's net "
                                "length with --net-length METRES");
  }
  const std::string what = override_length ? "--net-length" : scenario.name + ": net.length";
  if (!std::isfinite(*length) || *length <= 0.0) {
    throw std::invalid_argument(what + ": must be a positive number of metres, got " +
                                input::number(*length));
  }
  // The bound every reader of a scenario applies to its net.length (scenario_rules.cpp).
  const double diagonal = scenario.grid.size_m().norm();
  if (*length > diagonal) {
    throw std::invalid_argument(what + ": must be at most the map's diagonal (" +
                                input::number(diagonal) + " m), got " + input::number(*length) +
                                " m");
  }
  return *length;
}

WorldSetup setup_from_scenario(const core::Scenario& scenario, double net_length,
                               const ObjectParams& objects) {
  WorldSetup setup;
  setup.grid = scenario.grid;
  setup.start[index(Side::kLeft)] = scenario.start_left;
  setup.start[index(Side::kRight)] = scenario.start_right;
  setup.net_length = net_length;
  setup.objects.reserve(scenario.objects.size());
  for (const auto& spec : scenario.objects) {
    setup.objects.push_back(
        ObjectSetup{spec.position, spec.size, spec.mass.value_or(objects.default_mass)});
  }
  return setup;
}

}  // namespace duo::sim
