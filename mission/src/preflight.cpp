#include "duo/mission/preflight.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duo::mission {
namespace {

using controller::AgentState;
using hardware_bridge::BridgeState;

CheckLine ok(std::string name, std::string detail) {
  return {std::move(name), CheckLevel::kOk, std::move(detail)};
}
CheckLine failed(std::string name, std::string detail) {
  return {std::move(name), CheckLevel::kFailed, std::move(detail)};
}
CheckLine warning(std::string name, std::string detail) {
  return {std::move(name), CheckLevel::kWarning, std::move(detail)};
}

std::string seconds(double s) { return std::isfinite(s) ? fmt::format("{:.2f} s", s) : "ever"; }

// A stop of the operator's (or a mission's) holds until released: say how.
std::string with_release_hint(const std::string& reason) {
  return reason + " (release it with `duo stop --release` once it is safe)";
}

CheckLine check_bridge(bool left, const RobotView& r, double now, const MissionRules& rules) {
  const std::string name = std::string("bridge-") + robot_name(left);
  if (r.bridge_heard == 0) return failed(name, "no bridge_status heard: is duo-bridge running?");
  const double a = age(r.bridge_heard, now);
  if (a > rules.status_max_age) {
    return failed(name, fmt::format("bridge_status {} old (fresh within {})", seconds(a),
                                    seconds(rules.status_max_age)));
  }
  if (r.bridge_stop_engaged) {
    return failed(name, with_release_hint("a stop is engaged: " + r.bridge_reason));
  }
  if (r.bridge_state != BridgeState::kRunning) {
    return failed(name, fmt::format("{}{}, not running", r.bridge_state_text,
                                    r.bridge_reason.empty() ? "" : ": " + r.bridge_reason));
  }
  return ok(name, fmt::format("running, status {} old", seconds(a)));
}

CheckLine check_controller(bool left, const RobotView& r, double now, const MissionRules& rules) {
  const std::string name = std::string("controller-") + robot_name(left);
  if (r.controller_heard == 0) {
    return failed(name, "no controller_status heard: is duo-controller running?");
  }
  const double a = age(r.controller_heard, now);
  if (a > rules.status_max_age) {
    return failed(name, fmt::format("controller_status {} old (fresh within {})", seconds(a),
                                    seconds(rules.status_max_age)));
  }
  const std::string said =
      r.controller_state_text + (r.controller_reason.empty() ? "" : ": " + r.controller_reason);
  if (r.controller_state == AgentState::kIdle || r.controller_state == AgentState::kDone) {
    return ok(name, fmt::format("{} ({}), status {} old", r.controller_state_text,
                                r.controller_law.empty() ? "?" : r.controller_law, seconds(a)));
  }
  if (r.controller_state == AgentState::kStopped &&
      r.controller_reason.rfind("stop from ", 0) == 0) {
    return failed(name, with_release_hint(said));
  }
  return failed(name, said + ", not idle or done (another mission running?)");
}

CheckLine check_pose(bool left, const RobotView& r, const core::Plan& plan, double now,
                     const MissionRules& rules) {
  const std::string name = std::string("pose-") + robot_name(left);
  if (!r.pose) {
    return failed(
        name, fmt::format("no /duo/{}/pose heard: is the localiser running?", robot_name(left)));
  }
  const double a = age(r.pose_heard, now);
  if (a > rules.pose_max_age) {
    return failed(name, fmt::format("latest pose {} old (fresh within {})", seconds(a),
                                    seconds(rules.pose_max_age)));
  }
  if (r.pose_rate_hz < rules.pose_min_rate) {
    return failed(name, fmt::format("{:.0f} Hz, below the {:.0f} Hz the controllers need",
                                    r.pose_rate_hz, rules.pose_min_rate));
  }
  const core::Trajectory& t = left ? plan.left : plan.right;
  if (t.empty()) return failed(name, "the plan has no trajectory for it");
  const double distance = std::hypot(r.pose->x - t.front().x, r.pose->y - t.front().y);
  const double heading = angle_difference(r.pose->phi, t.front().phi);
  const std::string where = fmt::format(
      "at ({:.3f}, {:.3f}, {:.3f} rad): {:.3f} m and {:.3f} rad from the plan's start "
      "({:.3f}, {:.3f}, {:.3f} rad)",
      r.pose->x, r.pose->y, r.pose->phi, distance, heading, t.front().x, t.front().y,
      t.front().phi);
  if (distance > rules.start_distance || heading > rules.start_heading) {
    return failed(name, fmt::format("{}; allowed {:.2f} m / {:.2f} rad: move the robot there",
                                    where, rules.start_distance, rules.start_heading));
  }
  return ok(name, fmt::format("{:.0f} Hz, {}", r.pose_rate_hz, where));
}

CheckLine check_plan(const PreflightInput& in) {
  const core::Plan& p = in.plan;
  if (p.left.size() < 2 || p.left.size() != p.right.size()) {
    return failed("plan", fmt::format("no trajectories to run ({} and {} points)", p.left.size(),
                                      p.right.size()));
  }
  if (!in.feasibility) return failed("plan", in.scenario_problem);
  const auto& f = *in.feasibility;
  if (!f.feasible) {
    return failed(
        "plan",
        fmt::format("infeasible against scenario {}: {} violation{}, the first: {}",
                    in.scenario_name, f.violations.size(), f.violations.size() == 1 ? "" : "s",
                    core::describe(f.violations.front())));
  }
  return ok("plan", fmt::format("feasible against scenario {}: N = {}, {:.1f} s, net {:.3f} m",
                                in.scenario_name, p.left.size(), p.left.back().t - p.left.front().t,
                                p.net_length));
}

CheckLine check_clock(const ClockReading& c, const MissionRules& rules) {
  const std::string name = "clock " + c.agent;
  if (!c.offset) return failed(name, c.error.empty() ? "no estimate" : c.error);
  const std::string said = fmt::format("offset {:+.1f} ms (round trip {:.1f} ms)", *c.offset * 1000,
                                       c.round_trip * 1000);
  if (std::abs(*c.offset) > rules.clock_tolerance) {
    return failed(name, fmt::format("{}, over {:.0f} ms: synchronise the clocks (chrony, "
                                    "docs/operations.md)",
                                    said, rules.clock_tolerance * 1000));
  }
  return ok(name, said);
}

CheckLine check_net(const MonitorSnapshot& s, const core::Plan& plan, const MissionRules& rules) {
  std::vector<std::string> problems;
  for (const bool left : {true, false}) {
    const RobotView& r = s.robot(left);
    if (r.controller_heard == 0) continue;  // its controller line says so
    if (r.net_length <= 0) {
      problems.push_back(
          fmt::format("controller-{} has no net length configured "
                      "(controller.net_length)",
                      robot_name(left)));
    } else if (std::abs(r.net_length - plan.net_length) > rules.net_tolerance) {
      problems.push_back(fmt::format("controller-{} is configured for a {:.3f} m net",
                                     robot_name(left), r.net_length));
    }
  }
  if (problems.empty()) {
    return ok("net", fmt::format("{:.3f} m, as the robots are configured", plan.net_length));
  }
  std::string detail = fmt::format("the plan's net is {:.3f} m, but ", plan.net_length);
  for (std::size_t i = 0; i < problems.size(); ++i) detail += (i ? "; " : "") + problems[i];
  return warning("net", detail);
}

}  // namespace

double angle_difference(double a, double b) {
  const double d = std::remainder(a - b, 2 * std::numbers::pi);
  return std::abs(d);
}

std::vector<CheckLine> run_preflight(const PreflightInput& in, const MissionRules& rules) {
  const MonitorSnapshot& s = in.snapshot;
  std::vector<CheckLine> lines;
  for (const bool left : {true, false}) {
    lines.push_back(check_bridge(left, s.robot(left), s.taken, rules));
  }
  for (const bool left : {true, false}) {
    lines.push_back(check_controller(left, s.robot(left), s.taken, rules));
  }
  for (const bool left : {true, false}) {
    lines.push_back(check_pose(left, s.robot(left), in.plan, s.taken, rules));
  }
  lines.push_back(check_plan(in));
  for (const auto& c : in.clocks) lines.push_back(check_clock(c, rules));
  lines.push_back(check_net(s, in.plan, rules));
  return lines;
}

bool preflight_passed(const std::vector<CheckLine>& lines) {
  return std::none_of(lines.begin(), lines.end(),
                      [](const CheckLine& l) { return l.level == CheckLevel::kFailed; });
}

std::string format_check(const CheckLine& line) {
  const char* level = line.level == CheckLevel::kOk        ? "ok"
                      : line.level == CheckLevel::kWarning ? "WARNING"
                                                           : "FAILED";
  return fmt::format("{:<24} {:<8} {}", line.name, level, line.detail);
}

}  // namespace duo::mission
