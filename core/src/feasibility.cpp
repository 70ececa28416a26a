// The eight feasibility checks of ../shared/spec/plan.md, each measured on the plan's points as
// written, against the scenario's map before any inflation.
#include "duo/core/feasibility.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "duo/core/obstacle_distance.hpp"

namespace duo::core {
namespace {

// Tolerances of plan.md, by check.
constexpr double kEndPosition = 0.01;     // [m]   check 1
constexpr double kEndHeading = 0.02;      // [rad] check 1
constexpr double kStepSlack = 1.01;       //       check 2: +1 %
constexpr double kSeparation = 0.01;      // [m]   check 3
constexpr double kClearance = 0.02;       // [m]   checks 4 and 5
constexpr double kHeading = 0.35;         // [rad] check 8
constexpr double kHeadingMinStep = 0.01;  // [m] check 8 applies to longer steps only
constexpr double kInside = 1e-9;          // [m]   on the hull's boundary counts as inside

std::string fmt(double v, int precision = 3) {
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(precision);
  ss << v;
  return ss.str();
}
std::string fmt(const Vec2& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

Vec2 pos(const TrajectoryPoint& p) { return {p.x, p.y}; }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// p in the closed triangle abc (degenerate triangles: within kInside of their edges).
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double area2 = cross(b - a, c - a);
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  if (std::abs(area2) <= kInside * std::max(scale, 1e-12)) {
    return std::min({distance_to_segment(p, a, b), distance_to_segment(p, b, c),
                     distance_to_segment(p, c, a)}) <= kInside;
  }
  const double s = area2 > 0 ? 1.0 : -1.0;
  // Signed distances to the three edges, inward positive.
  const double da = s * cross(b - a, p - a) / (b - a).norm();
  const double db = s * cross(c - b, p - b) / (c - b).norm();
  const double dc = s * cross(a - c, p - c) / (a - c).norm();
  return da >= -kInside && db >= -kInside && dc >= -kInside;
}

}  // namespace

bool in_convex_hull(const Vec2& p, const std::array<Vec2, 4>& q) {
  // The hull of four points is the union of the four triangles of three of them.
  return in_triangle(p, q[0], q[1], q[2]) || in_triangle(p, q[0], q[2], q[3]) ||
         in_triangle(p, q[0], q[1], q[3]) || in_triangle(p, q[1], q[2], q[3]);
}

double separation_min(double net_length, double robot_radius) {
  return std::max(0.1 * net_length, 2.0 * robot_radius);
}

namespace {

class Checker {
 public:
  Checker(const Scenario& s, const Plan& p) : s_(s), p_(p), n_(p.left.size()) {}

  std::vector<Violation> run() {
    ends();
    steps();
    separation();
    clearance();
    objects();
    gathering();
    enclosure();
    heading();
    return std::move(out_);
  }

 private:
  using Robot = std::pair<const char*, const Trajectory*>;
  std::array<Robot, 2> robots() const {
    return {Robot{"left", &p_.left}, Robot{"right", &p_.right}};
  }

  void add(FeasibilityCheck check, std::optional<std::string> robot, long index,
           std::string detail) {
    out_.push_back({check, std::move(robot), static_cast<int>(index), std::move(detail)});
  }

  std::array<Vec2, 4> chord(std::size_t i) const {
    return {pos(p_.left[i]), pos(p_.left[i + 1]), pos(p_.right[i + 1]), pos(p_.right[i])};
  }

  // 1. Point 0 is the start pose, point N-1 the goal pose.
  void ends() {
    for (const auto& [name, traj] : robots()) {
      const bool left = std::string(name) == "left";
      const Pose2 ends[2] = {left ? s_.start_left : s_.start_right,
                             left ? s_.goal_left : s_.goal_right};
      const std::size_t at[2] = {0, n_ - 1};
      for (int e = 0; e < 2; ++e) {
        const TrajectoryPoint& p = (*traj)[at[e]];
        const double d = (pos(p) - ends[e].position()).norm();
        const double dphi = std::abs(wrap_angle(p.phi - ends[e].phi));
        if (d > kEndPosition || dphi > kEndHeading) {
          add(FeasibilityCheck::kEnds, name, static_cast<long>(at[e]),
              "point " + std::to_string(at[e]) + " is " + fmt(d) + " m and " + fmt(dphi) +
                  " rad from the " + (e == 0 ? "start" : "goal") + " pose (allowed " +
                  fmt(kEndPosition) + " m, " + fmt(kEndHeading) + " rad)");
        }
      }
    }
  }

  // 2. Step length and heading change within the limits, +1 %.
  void steps() {
    const double max_len = s_.planner.step_length_max * kStepSlack;
    const double max_turn = s_.planner.step_turn_max * kStepSlack;
    for (const auto& [name, traj] : robots()) {
      for (std::size_t i = 0; i + 1 < n_; ++i) {
        const double len = (pos((*traj)[i + 1]) - pos((*traj)[i])).norm();
        const double turn = std::abs(wrap_angle((*traj)[i + 1].phi - (*traj)[i].phi));
        if (len > max_len) {
          add(FeasibilityCheck::kSteps, name, static_cast<long>(i),
              "step " + std::to_string(i) + " moves " + fmt(len, 4) + " m, more than " +
                  fmt(max_len, 4) + " m (step_length_max + 1 %)");
        }
        if (turn > max_turn) {
          add(FeasibilityCheck::kSteps, name, static_cast<long>(i),
              "step " + std::to_string(i) + " turns " + fmt(turn, 4) + " rad, more than " +
                  fmt(max_turn, 4) + " rad (step_turn_max + 1 %)");
        }
      }
    }
  }

  // 3. d_min - 0.01 <= |left_i - right_i| <= net_length + 0.01.
  void separation() {
    const double d_min = separation_min(p_.net_length, s_.robot_radius);
    for (std::size_t i = 0; i < n_; ++i) {
      const double d = (pos(p_.left[i]) - pos(p_.right[i])).norm();
      if (d < d_min - kSeparation || d > p_.net_length + kSeparation) {
        add(FeasibilityCheck::kSeparation, std::nullopt, static_cast<long>(i),
            "the robots are " + fmt(d) + " m apart at point " + std::to_string(i) + ", outside [" +
                fmt(d_min - kSeparation) + ", " + fmt(p_.net_length + kSeparation) + "] m (d_min " +
                fmt(d_min) + ", net_length " + fmt(p_.net_length) + ", 0.01 m slack)");
      }
    }
  }

  // 4. Each point, and the points 1/4, 1/2, 3/4 of the way to the next, clear of obstacles.
  void clearance() {
    const double need = s_.robot_radius - kClearance;
    for (const auto& [name, traj] : robots()) {
      for (std::size_t i = 0; i < n_; ++i) {
        const Vec2 a = pos((*traj)[i]);
        const Vec2 b = i + 1 < n_ ? pos((*traj)[i + 1]) : a;
        double worst = std::numeric_limits<double>::infinity();
        double worst_f = 0;
        ObstacleHit worst_hit;
        for (const double f : {0.0, 0.25, 0.5, 0.75}) {
          if (f > 0 && i + 1 >= n_) break;
          const ObstacleHit hit = nearest_obstacle(s_.grid, a + f * (b - a), need);
          if (hit.distance < worst) {
            worst = hit.distance;
            worst_f = f;
            worst_hit = hit;
          }
        }
        if (worst < need) {
          add(FeasibilityCheck::kClearance, name, static_cast<long>(i),
              (worst_f == 0 ? "point " + std::to_string(i)
                            : fmt(worst_f, 2) + " of the way from point " + std::to_string(i)) +
                  " is " + fmt(worst, 4) + " m from " +
                  (worst_hit.map_edge
                       ? std::string("the edge of the map")
                       : "the obstacle cell at " +
                             fmt(s_.grid.cell_center(worst_hit.cell.x(), worst_hit.cell.y()))) +
                  ", less than " + fmt(need, 4) + " m (robot.radius - 0.02)");
        }
      }
    }
  }

  // 5. Every point clear of every object's centre by r + size/sqrt(2) - 0.02.
  void objects() {
    for (const auto& [name, traj] : robots()) {
      for (std::size_t i = 0; i < n_; ++i) {
        for (std::size_t j = 0; j < s_.objects.size(); ++j) {
          const ObjectSpec& o = s_.objects[j];
          const double need = s_.robot_radius + o.size / std::sqrt(2.0) - kClearance;
          const double d = (pos((*traj)[i]) - o.position).norm();
          if (d < need) {
            add(FeasibilityCheck::kObjects, name, static_cast<long>(i),
                "point " + std::to_string(i) + " is " + fmt(d, 4) +
                    " m from the centre of objects[" + std::to_string(j) + "] at " +
                    fmt(o.position) + ", less than " + fmt(need, 4) + " m: the robot runs it over");
          }
        }
      }
    }
  }

  // 6. Each object's centre inside the chord hull of at least one step.
  void gathering() {
    for (std::size_t j = 0; j < s_.objects.size(); ++j) {
      bool gathered = false;
      for (std::size_t i = 0; i + 1 < n_ && !gathered; ++i) {
        gathered = in_convex_hull(s_.objects[j].position, chord(i));
      }
      if (!gathered) {
        add(FeasibilityCheck::kGathering, std::nullopt, static_cast<long>(j),
            "objects[" + std::to_string(j) + "] at " + fmt(s_.objects[j].position) +
                " is never under the net: no step's chord passes over it");
      }
    }
  }

  // 7. No obstacle cell's centre inside any step's chord hull.
  void enclosure() {
    const OccupancyGrid& g = s_.grid;
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      const auto q = chord(i);
      Vec2 lo = q[0], hi = q[0];
      for (const auto& v : q) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const Eigen::Vector2i c0 = g.cell_of(lo), c1 = g.cell_of(hi);
      int count = 0;
      Vec2 first;
      for (int iy = std::max(0, c0.y()); iy <= std::min(g.height() - 1, c1.y()); ++iy) {
        for (int ix = std::max(0, c0.x()); ix <= std::min(g.width() - 1, c1.x()); ++ix) {
          if (!g.occupied(ix, iy)) continue;
          const Vec2 c = g.cell_center(ix, iy);
          if (in_convex_hull(c, q)) {
            if (count++ == 0) first = c;
          }
        }
      }
      if (count > 0) {
        add(FeasibilityCheck::kEnclosure, std::nullopt, static_cast<long>(i),
            "step " + std::to_string(i) + " encloses " + std::to_string(count) + " obstacle cell" +
                (count > 1 ? "s" : "") + " in the net, the first at " + fmt(first));
      }
    }
  }

  // 8. The heading agrees with the direction of motion (or its reverse) within 0.35 rad.
  void heading() {
    for (const auto& [name, traj] : robots()) {
      for (std::size_t i = 0; i + 1 < n_; ++i) {
        const Vec2 step = pos((*traj)[i + 1]) - pos((*traj)[i]);
        if (step.norm() <= kHeadingMinStep) continue;
        const double motion = std::atan2(step.y(), step.x());
        const double off = std::abs(wrap_angle((*traj)[i].phi - motion));
        const double off_reversed = std::numbers::pi - off;  // backing up
        if (off > kHeading && off_reversed > kHeading) {
          add(FeasibilityCheck::kHeading, name, static_cast<long>(i),
              "heading " + fmt((*traj)[i].phi) + " rad at point " + std::to_string(i) + " is " +
                  fmt(std::min(off, off_reversed)) + " rad off its motion " + fmt(motion) +
                  " rad (allowed " + fmt(kHeading) + ", forwards or backwards)");
        }
      }
    }
  }

  const Scenario& s_;
  const Plan& p_;
  std::size_t n_;
  std::vector<Violation> out_;
};

}  // namespace

FeasibilityReport check_plan(const Scenario& scenario, const Plan& plan) {
  if (plan.left.empty() || plan.left.size() != plan.right.size()) {
    throw std::invalid_argument(
        "check_plan: the trajectories must be non-empty and of equal "
        "length, got " +
        std::to_string(plan.left.size()) + " and " + std::to_string(plan.right.size()) + " points");
  }
  FeasibilityReport report;
  report.violations = Checker(scenario, plan).run();
  report.feasible = report.violations.empty();
  return report;
}

std::string describe(const Violation& v) {
  std::string out =
      "check " + std::to_string(check_number(v.check)) + " (" + to_string(v.check) + ")";
  if (v.robot) out += " " + *v.robot;
  if (v.index >= 0) out += " [" + std::to_string(v.index) + "]";
  return out + ": " + v.detail;
}

}  // namespace duo::core
