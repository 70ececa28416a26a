#include "status/status_board.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "duo/hardware_bridge/control_table.hpp"

namespace duo::cli::status {
namespace {

using duo::mission::RobotView;
using hardware_bridge::BridgeState;

constexpr std::size_t kLabelWidth = 11;  // "controller " and the column after it

class Lines {
 public:
  explicit Lines(std::size_t robot_width) : robot_width_(robot_width) {}
  void add(const std::string& label, const std::string& robot, const std::string& text) {
    lines_.push_back(fmt::format("{:<{}}{:<{}}{}", label, kLabelWidth, robot, robot_width_, text));
  }
  //! A line under the one before, in its text's column.
  void under(const std::string& text) { add("", "", text); }
  std::vector<std::string> take() { return std::move(lines_); }

 private:
  std::size_t robot_width_;
  std::vector<std::string> lines_;
};

std::string ms(double seconds) { return fmt::format("{:.2f} ms", seconds * 1000); }

std::string or_unknown(const std::string& state) { return state.empty() ? "?" : state; }

std::string with_reason(const std::string& state, const std::string& reason) {
  return reason.empty() ? or_unknown(state) : fmt::format("{} ({})", or_unknown(state), reason);
}

//! What comes first on a source's line: its state when fresh, else how long it has been quiet.
//! nullopt when it was never heard (the caller writes the MISSING line).
std::optional<std::string> state_part(double heard, double now, double limit,
                                      const std::string& state) {
  switch (freshness(heard, now, limit)) {
    case Freshness::kMissing:
      return std::nullopt;
    case Freshness::kStale:
      return fmt::format("STALE {:.1f} s (limit {:g} s), was {}", now - heard, limit, state);
    case Freshness::kFresh:
      break;
  }
  return state;
}

std::string missing(const std::string& topic) { return fmt::format("MISSING (no {})", topic); }

void bridge_lines(Lines& out, std::vector<std::string>& problems, const std::string& robot,
                  const RobotView& r, const StatusInput& in, const StaleLimits& limits) {
  const auto head = state_part(r.bridge_heard, in.now, limits.bridge,
                               with_reason(r.bridge_state_text, r.bridge_reason));
  if (!head) {
    out.add("bridge", robot, missing("/duo/" + robot + "/bridge_status"));
    problems.push_back("bridge " + robot + " MISSING");
    return;
  }
  if (freshness(r.bridge_heard, in.now, limits.bridge) == Freshness::kStale) {
    problems.push_back("bridge " + robot + " STALE");
  } else if (r.bridge_state == BridgeState::kFault ||
             r.bridge_state == BridgeState::kDisconnected) {
    problems.push_back("bridge " + robot + " " + r.bridge_state_text);
  }
  const auto& c = r.bridge_cycle;
  out.add("bridge", robot,
          fmt::format("{}{}  cycle {:.1f} Hz, period p99 {} max {}, {} overruns  bus errors {} "
                      "({} retries)",
                      *head, r.bridge_stop_engaged ? ", stop engaged" : "", c.rate_hz,
                      ms(c.period_p99), ms(c.period_max), c.overruns, r.bus_errors, r.bus_retries));
  for (const auto& s : r.servos) {
    out.under(fmt::format("servo {} {:<12} {:5.1f} C  {:5.2f} V  hardware errors: {}{}", s.id,
                          s.joint, s.temperature_c, s.voltage_v,
                          hardware_bridge::xm430::describe_hardware_error(s.hardware_error),
                          s.alert ? "  ALERT" : ""));
  }
}

void controller_line(Lines& out, std::vector<std::string>& problems, const std::string& robot,
                     const RobotView& r, const StatusInput& in, const StaleLimits& limits) {
  const auto head = state_part(r.controller_heard, in.now, limits.controller,
                               with_reason(r.controller_state_text, r.controller_reason));
  if (!head) {
    out.add("controller", robot, missing("/duo/" + robot + "/controller_status"));
    problems.push_back("controller " + robot + " MISSING");
    return;
  }
  if (freshness(r.controller_heard, in.now, limits.controller) == Freshness::kStale) {
    problems.push_back("controller " + robot + " STALE");
  }
  out.add("controller", robot,
          fmt::format("{}  {}  plan {}  error {:.3f} m (rms {:.3f} max {:.3f})  payload {:.2f} "
                      "kg  drag {:.2f} N{}",
                      *head, or_unknown(r.controller_law), r.plan_id, r.tracking_error,
                      r.tracking_error_rms, r.tracking_error_max, r.payload_mass_estimate,
                      r.drag_force_estimate, r.torque_saturated ? "  torque saturated" : ""));
}

void localizer_line(Lines& out, const std::string& robot, const RobotView& r, const StatusInput& in,
                    const StaleLimits& limits) {
  const auto head = state_part(r.localizer_heard, in.now, limits.localizer,
                               with_reason(r.localizer_state_text, r.localizer_reason));
  if (!head) {
    out.add("localizer", robot, missing("/duo/" + robot + "/localizer_status"));
    return;
  }
  out.add("localizer", robot,
          fmt::format("{}  match {:.2f} ({} beams)  scan {:.1f} Hz", *head, r.match_quality,
                      r.beams_used, r.scan_rate_hz));
}

// The planner is not among the problems: planning may be local (duo plan without --remote).
void planner_line(Lines& out, const PlannerView& p, double now, const StaleLimits& limits) {
  std::string text = p.servers.empty()
                         ? std::string("not seen (nothing serves /duo/plan)")
                         : fmt::format("{} serves /duo/plan", fmt::join(p.servers, ", "));
  if (p.load) {
    const auto& l = *p.load;
    std::string load = fmt::format(
        "busy {}/{} workers, queue {}/{}  accepted {} refused {} finished {}", l.running, l.workers,
        l.queued, l.queue_limit, l.accepted, l.refused, l.finished);
    if (!l.last_request_id.empty()) {
      load += fmt::format(" (last: {} {} in {:.1f} s)", l.last_request_id, l.last_outcome,
                          l.last_seconds);
    }
    text += "  " + *state_part(p.load_heard, now, limits.planner, load);
  } else if (!p.servers.empty()) {
    text += "  (no /duo/planner/status heard)";
  }
  out.add("planner", "", text);
  if (p.progress) {
    const auto& g = *p.progress;
    out.under(fmt::format(
        "last progress {:.1f} s ago: request {} {}, iteration {}, cost {:.4g}, {:.1f} s in",
        now - p.progress_heard, g.request_id, g.stage, g.iteration, g.cost, g.elapsed));
  }
}

void mission_line(Lines& out, const StatusInput& in, const StaleLimits& limits) {
  if (!in.mission) {
    out.add("mission", "", "none (nothing on /duo/mission)");
    return;
  }
  const auto& m = *in.mission;
  std::string what =
      fmt::format("{} plan {}: {} {:.1f} s ({:.0f} %)", or_unknown(m.scenario), m.plan_id,
                  duo::mission::to_string(m.state), m.elapsed, m.progress * 100);
  if (m.objects_total > 0)
    what += fmt::format(", objects in net {}/{}", m.objects_in_net, m.objects_total);
  if (!m.message.empty()) what += "  " + m.message;
  out.add("mission", "", *state_part(in.mission_heard, in.now, limits.mission, what));
}

std::string clock_part(const duo::mission::ClockReading& c, const std::string& agent,
                       double tolerance) {
  if (!c.offset) return agent + " not measured";
  const bool off = std::abs(*c.offset) > tolerance;
  return fmt::format("{} {:+.2f} ms (+-{}){}", agent, *c.offset * 1000, ms(c.round_trip / 2),
                     off ? fmt::format(" OFF (beyond {:g} ms)", tolerance * 1000) : "");
}

void clock_line(Lines& out, const std::string& robot, const StatusInput& in) {
  std::vector<std::string> parts;
  for (const char* agent : {"bridge", "controller"}) {
    const std::string name = std::string(agent) + "-" + robot;
    const auto it =
        std::find_if(in.clocks->begin(), in.clocks->end(),
                     [&](const duo::mission::ClockReading& c) { return c.agent == name; });
    if (it != in.clocks->end()) parts.push_back(clock_part(*it, agent, in.clock_tolerance));
  }
  if (!parts.empty()) out.add("clock", robot, fmt::format("{}", fmt::join(parts, "  ")));
}

}  // namespace

Freshness freshness(double heard, double now, double limit) {
  if (heard <= 0) return Freshness::kMissing;
  return now - heard > limit ? Freshness::kStale : Freshness::kFresh;
}

Screen render(const StatusInput& in, const StaleLimits& limits) {
  std::size_t robot_width = 0;
  for (const auto& [robot, view] : in.robots) robot_width = std::max(robot_width, robot.size());
  Lines out(robot_width + 2);
  Screen screen;
  for (const auto& [robot, r] : in.robots) bridge_lines(out, screen.problems, robot, r, in, limits);
  for (const auto& [robot, r] : in.robots) {
    controller_line(out, screen.problems, robot, r, in, limits);
  }
  for (const auto& [robot, r] : in.robots) localizer_line(out, robot, r, in, limits);
  planner_line(out, in.planner, in.now, limits);
  mission_line(out, in, limits);
  if (in.clocks) {
    for (const auto& [robot, r] : in.robots) clock_line(out, robot, in);
  }
  screen.lines = out.take();
  screen.lines.push_back(screen.problems.empty()
                             ? std::string("ok: every bridge and controller heard")
                             : fmt::format("{} problem{}: {}", screen.problems.size(),
                                           screen.problems.size() == 1 ? "" : "s",
                                           fmt::join(screen.problems, "; ")));
  return screen;
}

}  // namespace duo::cli::status
