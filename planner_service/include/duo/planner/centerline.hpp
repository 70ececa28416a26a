#pragma once
// Stage 1, the centerline of the paper's Sec. II-B: from the start midpoint through every
// merged circle's centre to the goal midpoint.
//
// Legs are planned with a deterministic search, not a sampling planner: Dijkstra on the map's
// own cells (8-connected), where a cell is valid when its clearance is at least the safety
// margin and each step costs its length times a penalty that grows as clearance falls below
// the room the duo needs side by side. One search from each waypoint gives every leg length
// for the visit order and every leg path. The path is shortened by line-of-sight shortcuts
// (never through less clearance than the cells they replace), its corners rounded by bounded
// Chaikin cuts, and it is resampled to N equally spaced points with headings. It leaves the
// start along the start heading and reaches the goal along the goal heading (straight leads),
// so the duo drives off and arrives the way it faces (forwards). With waypoint_slack > 0 the
// path passes within that distance of each centre rather than through it (the net spans it).

#include <optional>
#include <string>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/geometry.hpp"
#include "duo/core/scenario.hpp"

namespace duo::planner {

struct CenterlineOptions {
  double clearance_min{0.21};        // a cell is valid with at least this clearance [m]
  double clearance_preferred{0.42};  // below this, steps cost more (the duo fits side by side)
  double clearance_penalty{4.0};     // cost multiplier slope per unit of missing clearance
  int exact_order_max{12};           // circles up to which the visit order is exact (DP)
  double corner_cut_max{0.6};        // longest cut of one corner rounding [m]
  int corner_rounds{4};              // Chaikin iterations
  double lead_length{0.4};           // straight lead along the start and goal headings [m]
  double waypoint_slack{0.0};        // a circle's waypoint may sit this far from its centre [m]
  void validate() const;             // throws std::invalid_argument naming the field
};

//! A leg with no path: which leg and why (the planner reports it as `infeasible`).
class NoPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Centerline {
  std::vector<core::Vec2> polyline;  // shortened and rounded, start midpoint to goal midpoint
  std::vector<int> visit_order;      // circle indices in the order visited
  double length{0.0};                // of the polyline [m]
};

//! Order of visiting M waypoints between a fixed start (row/col 0) and goal (row/col M+1) of
//! the (M+2)x(M+2) leg-cost matrix, minimising the summed cost. Exact (Held-Karp) for
//! M <= exact_max, nearest neighbour then 2-opt above. Returns waypoint numbers 1..M.
std::vector<int> order_visits(const std::vector<std::vector<double>>& cost, int exact_max);

//! Total cost of visiting `order` (numbers 1..M) between start 0 and goal M+1.
double tour_cost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order);

//! Plans the centerline. Throws NoPathError naming the leg when a waypoint is unreachable.
Centerline build_centerline(const core::Scenario& scenario, const core::DistanceField& field,
                            const CenterlineOptions& options);

//! Resamples a polyline to n >= 2 points equally spaced in arc length; headings follow the
//! tangent (unwrapped), except the first and last, which are `start_heading`, `goal_heading`
//! (unwrapped to the nearest equivalent of their neighbour).
std::vector<core::Pose2> resample(const std::vector<core::Vec2>& polyline, int n,
                                  double start_heading, double goal_heading);

//! Averages the (unwrapped) headings of densely resampled poses over `window` metres of arc
//! (triangular), ends kept. A polyline's tangent jumps at every vertex, and the robots' points
//! on its normals would jump with it (by offset x angle); averaged, each corner becomes a turn
//! of radius about window / angle.
void smooth_headings(std::vector<core::Pose2>& poses, double window);

//! Length of a polyline [m].
double polyline_length(const std::vector<core::Vec2>& polyline);

}  // namespace duo::planner
