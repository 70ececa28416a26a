#pragma once
// The PlanTask request on the wire <-> a scenario. The request carries the whole task (grid,
// rectangles, objects, poses, robot, net, planner options), so the client's files never need to
// be on the server's machine; a map image travels as its grid.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/core/scenario.hpp"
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
    a.field("max_grid_cells", max_grid_cells, "cells", Rule::positive(), "100 m x 100 m at 5 cm");
    a.field("max_objects", max_objects, "", Rule::positive(), "objects in one request");
    a.field("max_obstacles", max_obstacles, "", Rule::non_negative(), "rectangles in one request");
    a.field("max_N", max_N, "", Rule::at_least(3), "points per robot trajectory");
    a.field("max_iterations", max_iterations, "", Rule::at_least(1), "N_total of Algorithm 1");
    a.field("max_planning_time_s", max_planning_time_s, "s", Rule::positive(),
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
