#pragma once
// A world's setup from a scenario (../shared/spec/scenario.md) and the net length to simulate.

#include <optional>

#include "duo/core/scenario.hpp"
#include "duo/sim/params.hpp"
#include "duo/sim/world.hpp"

namespace duo::sim {

//! The net length to simulate: `override_length` when given (the plan's length, which the
//! demo passes), else the scenario's fixed `net.length`. Throws std::invalid_argument when
//! neither exists (net.length: auto needs the planner's choice) or the value is not positive.
double choose_net_length(const core::Scenario& scenario, std::optional<double> override_length);

//! Map, start poses, net and objects (size per object; mass per object, else the default).
WorldSetup setup_from_scenario(const core::Scenario& scenario, double net_length,
                               const ObjectParams& objects);

}  // namespace duo::sim
