#pragma once
// The PlanTask request on the wire <-> a scenario. The request carries the whole task (grid,
// rectangles, objects, poses, robot, net, planner options), so the client's files never need to
// be on the server's machine; a map image travels as its grid.

#include <cstddef>
#include <stdexcept>
#include <string>

#include "duo/core/scenario.hpp"
#include "duo_msgs/srv/PlanTask.h"

namespace duo::planner_service {

//! What the service accepts, from its config. A request beyond any of them is refused.
struct RequestLimits {
  std::size_t max_grid_cells{4'000'000};  // 100 m x 100 m at 5 cm
  int max_objects{1000};
  int max_obstacles{10000};
  int max_N{2000};
  int max_iterations{64};  // N_total of Algorithm 1
  double max_planning_time_s{120.0};
  void validate() const;  // throws std::invalid_argument naming the field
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

//! Decodes and validates a request: sizes, finiteness and the limits first (before allocating
//! anything the request asks for), then every rule of scenario.md via
//! core::validate_and_finish. Throws BadRequest with a message naming the field.
core::Scenario decode_request(const duo_msgs::srv::PlanTask_Request& request,
                              const RequestLimits& limits);

}  // namespace duo::planner_service
