#include "duo/planner/ompl_legs.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/samplers/DeterministicStateSampler.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "duo/common/log.hpp"
#include "duo/planner/centerline.hpp"
#include "require.hpp"

namespace duo::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's console goes to our "planner" log, below its warnings: a failed leg is reported by
// the NoPathError, and OMPL's own lines ("Found 1 solution", the note that the seed is set
// again after random numbers were drawn, which is exactly what we do) are for debugging.
class OmplToSpdlog : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    auto l = duo::log::get("planner");
    if (level >= ompl::msg::LOG_WARN) {
      l->debug("ompl: {}", text);
    } else {
      l->trace("ompl: {}", text);
    }
  }
};

void route_ompl_console() {
  static std::once_flag once;
  std::call_once(once, [] {
    static OmplToSpdlog handler;
    ompl::msg::useOutputHandler(&handler);
  });
}

// OMPL hands out each new generator's seed from one process-wide sequence: resetting it and
// creating a leg's generators under this lock gives every leg the same ones.
std::mutex& seed_mutex() {
  static std::mutex m;
  return m;
}

double clearance_penalty(double clearance, const OmplLegOptions& o) {
  const double missing = std::max(0.0, o.clearance_preferred - clearance);
  return 1.0 + o.clearance_penalty * missing / o.clearance_preferred;
}

core::Vec2 position(const ob::State* s) {
  const auto* d = s->as<ob::DubinsStateSpace::StateType>();
  return {d->getX(), d->getY()};
}

// The grid's leg cost in OMPL's terms: the integral of the clearance penalty along the leg.
class ClearanceObjective : public ob::StateCostIntegralObjective {
 public:
  ClearanceObjective(const ob::SpaceInformationPtr& si, const core::DistanceField& field,
                     const OmplLegOptions& o)
      : ob::StateCostIntegralObjective(si, false), field_(field), options_(o) {}
  ob::Cost stateCost(const ob::State* s) const override {
    return ob::Cost(clearance_penalty(field_.distance(position(s)), options_));
  }

 private:
  const core::DistanceField& field_;
  const OmplLegOptions& options_;
};

std::string describe_failure(const std::string& leg, const OmplLegOptions& o) {
  std::ostringstream msg;
  msg << "centerline: no path from " << leg << " with clearance " << o.clearance_min
      << " m and turning radius " << o.turning_radius << " m (OMPL RRT*, " << o.iterations
      << " iterations)";
  return msg.str();
}

}  // namespace

void OmplLegOptions::validate() const {
  internal::require_positive("ompl legs", "turning_radius", turning_radius);
  internal::require_positive("ompl legs", "clearance_min", clearance_min);
  internal::require_positive("ompl legs", "clearance_preferred", clearance_preferred);
  internal::require_positive("ompl legs", "time_limit_s", time_limit_s);
  internal::require_positive("ompl legs", "range", range);
  internal::require_positive("ompl legs", "goal_tolerance", goal_tolerance);
  internal::require_positive("ompl legs", "spacing", spacing);
  if (iterations < 1) throw std::invalid_argument("ompl legs: iterations must be >= 1");
  if (seed < 1) throw std::invalid_argument("ompl legs: seed must be >= 1");
  if (clearance_penalty < 0)
    throw std::invalid_argument("ompl legs: clearance_penalty must be >= 0");
}

OmplLeg plan_ompl_leg(const core::DistanceField& field, const core::Pose2& from,
                      const core::Pose2& to, const std::string& leg,
                      const OmplLegOptions& options) {
  options.validate();
  route_ompl_console();
  const core::OccupancyGrid& grid = field.grid();
  auto space = std::make_shared<ob::DubinsStateSpace>(options.turning_radius);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, grid.origin().x());
  bounds.setLow(1, grid.origin().y());
  bounds.setHigh(0, grid.origin().x() + grid.width() * grid.resolution());
  bounds.setHigh(1, grid.origin().y() + grid.height() * grid.resolution());
  space->setBounds(bounds);
  // OMPL's Halton sequence instead of random samples.
  space->setStateSamplerAllocator([](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<ob::SE2DeterministicStateSampler>(s);
  });

  // Valid with the minimum clearance; near its own ends a leg may have less, as the grid's
  // waypoint cells (a start midpoint may sit closer to a wall than the path may pass).
  const core::Vec2 a = from.position(), b = to.position();
  const double floor_a = std::min(options.clearance_min, field.distance(a)) - 1e-6;
  const double floor_b = std::min(options.clearance_min, field.distance(b)) - 1e-6;
  constexpr double kNearEnd = 0.3;  // [m]
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&field, &options, a, b, floor_a, floor_b, raw = si.get()](const ob::State* s) {
        if (!raw->satisfiesBounds(s)) return false;
        const core::Vec2 p = position(s);
        const double d = field.distance(p);
        if (d >= options.clearance_min) return true;
        return ((p - a).norm() < kNearEnd && d >= floor_a) ||
               ((p - b).norm() < kNearEnd && d >= floor_b);
      });
  si->setMotionValidator(std::make_shared<ob::DubinsMotionValidator>(si));
  // Motions are checked every half cell: the clearance changes by at most the distance moved,
  // so between two checked states it is at most a quarter cell below the smaller of theirs.
  si->setStateValidityCheckingResolution(0.5 * grid.resolution() / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::DubinsStateSpace> start(space);
  start->setXY(a.x(), a.y());
  start->setYaw(from.phi);
  if (!si->isValid(start.get())) throw NoPathError(describe_failure(leg, options));

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  ob::ScopedState<ob::DubinsStateSpace> goal(space);
  goal->setXY(b.x(), b.y());
  goal->setYaw(to.phi);
  pdef->setGoalState(goal, options.goal_tolerance);
  auto objective = std::make_shared<ClearanceObjective>(si, field, options);
  pdef->setOptimizationObjective(objective);

  std::shared_ptr<og::RRTstar> planner;
  std::unique_ptr<og::PathSimplifier> simplifier;
  {
    // Every generator this leg uses is created here, from the fixed seed.
    std::lock_guard<std::mutex> lock(seed_mutex());
    ompl::RNG::setSeed(options.seed);
    planner = std::make_shared<og::RRTstar>(si);
    simplifier = std::make_unique<og::PathSimplifier>(si, pdef->getGoal(), objective);
    planner->setProblemDefinition(pdef);
    planner->setRange(options.range);
    planner->setup();
  }
  ob::IterationTerminationCondition by_count(static_cast<unsigned>(options.iterations));
  const ob::PlannerTerminationCondition by_time =
      ob::timedPlannerTerminationCondition(options.time_limit_s);
  const ob::PlannerStatus status =
      planner->solve(ob::plannerOrTerminationCondition(by_count, by_time));
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    throw NoPathError(describe_failure(leg, options));
  if (by_count.getTimesCalled() < static_cast<unsigned>(options.iterations)) {
    duo::log::get("planner")->warn(
        "centerline: leg from {} stopped at the {} s time limit after {} iterations: not "
        "reproducible",
        leg, options.time_limit_s, by_count.getTimesCalled());
  }

  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  // Shortcuts (Dubins curves between kept states: still curvature-bounded), then fewer states.
  simplifier->reduceVertices(path);
  simplifier->shortcutPath(path);
  simplifier->collapseCloseVertices(path);
  if (!path.check()) throw NoPathError(describe_failure(leg, options));

  OmplLeg out;
  out.iterations = static_cast<int>(by_count.getTimesCalled());
  out.length = path.length();
  out.cost = path.cost(objective).value();
  path.interpolate(
      std::max<unsigned>(2, static_cast<unsigned>(std::ceil(out.length / options.spacing)) + 1));
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* d = path.getState(k)->as<ob::DubinsStateSpace::StateType>();
    out.poses.push_back({d->getX(), d->getY(), d->getYaw()});
  }
  return out;
}

}  // namespace duo::planner
