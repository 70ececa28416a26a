#pragma once
// The PlanTask request on the wire <-> a scenario. The request carries the whole task (grid,
// rectangles, objects, poses, robot, net, planner options), so the client's files never need to
// be on the server's machine; a map image travels as its grid.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/core/map_image.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/request.hpp"
#include "duo_msgs/srv/PlanTask.h"

namespace duo::planner_service {

//! What the service accepts, from its config. A request beyond any of them is refused.
struct RequestLimits {
  // A signed count: the config reader range-checks each integer type, and cells fit easily.
  std::int64_t max_grid_cells{4'000'000};  // 100 m x 100 m at 5 cm
  int max_objects{1000};
  int max_obstacles{10000};
  int max_N{2000};
  int max_iterations{64};  // N_total of Algorithm 1
  double max_planning_time_s{120.0};

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    // Each up to what any reader of a task accepts (core's kMax...): a service cannot be
    // configured into allocating what no scenario file could ask for.
    a.field("max_grid_cells", max_grid_cells, "cells", Rule::in(1, core::kMaxMapCells),
            "100 m x 100 m at 5 cm");
    a.field("max_objects", max_objects, "", Rule::in(1, core::kMaxObjects),
            "objects in one request");
    a.field("max_obstacles", max_obstacles, "", Rule::in(0, core::kMaxObstacles),
            "rectangles in one request");
    a.field("max_N", max_N, "", Rule::in(3, core::kMaxPoints), "points per robot trajectory");
    a.field("max_iterations", max_iterations, "", Rule::in(1, core::kMaxIterations),
            "N_total of Algorithm 1");
    a.field("max_planning_time_s", max_planning_time_s, "s",
            Rule::above_up_to(0, planner::kMaxPlanningTime),
            "per request; a request's own max_time can only lower it");
  }
};

//! A refused request: what() says which field and why (it becomes the reply's message).
class BadRequest : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Encodes a validated scenario. The grid goes as it is (rectangles already painted on), the
//! rectangles too (for plots); occupied cells are 100, free 0.
duo_msgs::srv::PlanTask_Request encode_request(const core::Scenario& scenario,
                                               const std::string& request_id,
                                               double max_time_s = 0.0);

//! Decodes and validates a request: sizes and the limits first (before allocating anything the
//! request asks for), then the robot, net and planner options by their field lists (the rules
//! a scenario file's sections follow), finiteness of the rest, and every rule of scenario.md
//! via core::validate_and_finish. Throws BadRequest with a message naming the field.
core::Scenario decode_request(const duo_msgs::srv::PlanTask_Request& request,
                              const RequestLimits& limits);

}  // namespace duo::planner_service
