#include "trace_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "duo/core/chart.hpp"
#include "duo/mission/tracking.hpp"

namespace duo::cli::demo {
namespace {

core::Pose2 robot_pose(const nlohmann::json& j) {
  return {j.at("x").get<double>(), j.at("y").get<double>(), j.at("phi").get<double>()};
}

std::vector<core::Vec2> net_joints(const nlohmann::json& net) {
  std::vector<core::Vec2> out;
  out.reserve(net.size());
  for (const auto& p : net) out.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
  return out;
}

std::array<double, 2> wheel_torques(const nlohmann::json& robot) {
  const nlohmann::json& w = robot.at("wheel_torque");
  return {w.at(0).get<double>(), w.at(1).get<double>()};
}

}  // namespace

Trace read_trace(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw TraceError(file.string() + ": cannot open the simulator's trace");
  Trace trace;
  std::string line;
  int number = 0;
  bool cut_short = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (cut_short)
      throw TraceError(file.string() + ":" + std::to_string(number - 1) + ": not JSON");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error&) {
      cut_short = true;  // acceptable only as the last line
      continue;
    }
    if (j.contains("type")) continue;  // the header
    try {
      trace.samples.push_back({j.at("t").get<double>(), robot_pose(j.at("left")),
                               robot_pose(j.at("right")), wheel_torques(j.at("left")),
                               wheel_torques(j.at("right")), net_joints(j.at("net"))});
      trace.final_objects.clear();
      for (const auto& o : j.at("objects"))
        trace.final_objects.emplace_back(o.at(0).get<double>(), o.at(1).get<double>());
    } catch (const nlohmann::json::exception& e) {
      throw TraceError(file.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  if (trace.samples.empty()) throw TraceError(file.string() + ": no samples in the trace");
  return trace;
}

TrackingError tracking_error(const Trace& trace, bool left, const core::Trajectory& reference,
                             double plan_offset, double mission_end) {
  TrackingError e;
  if (reference.empty()) return e;
  double sum_sq = 0;
  for (const auto& s : trace.samples) {
    const double plan_time = s.t - plan_offset;
    if (plan_time < 0 || plan_time > mission_end) continue;
    const core::Pose2& p = left ? s.left : s.right;
    const double d = (p.position() - duo::mission::reference_position(reference, plan_time)).norm();
    sum_sq += d * d;
    e.max_m = std::max(e.max_m, d);
    ++e.samples;
  }
  if (e.samples > 0) e.rms_m = std::sqrt(sum_sq / e.samples);
  return e;
}

LocalisationError localisation_error(const Trace& trace, bool left,
                                     const std::vector<duo::mission::PoseSample>& poses,
                                     double trace_epoch) {
  LocalisationError e;
  const auto& s = trace.samples;
  if (s.size() < 2) return e;
  double sum_sq = 0, heading_sq = 0;
  std::size_t k = 0;  // poses come in stamp order: the trace is walked once
  for (const auto& pose : poses) {
    const double t = pose.stamp - trace_epoch;
    if (t < s.front().t || t > s.back().t) continue;
    while (k + 2 < s.size() && s[k + 1].t < t) ++k;
    const core::Pose2& a = left ? s[k].left : s[k].right;
    const core::Pose2& b = left ? s[k + 1].left : s[k + 1].right;
    const double span = s[k + 1].t - s[k].t;
    const double u = span > 0 ? std::clamp((t - s[k].t) / span, 0.0, 1.0) : 0.0;
    const core::Pose2 truth = core::interpolate(a, b, u);
    const double d = (core::Vec2(pose.x, pose.y) - truth.position()).norm();
    const double dphi = core::wrap_angle(pose.phi - truth.phi);
    sum_sq += d * d;
    heading_sq += dphi * dphi;
    e.max_m = std::max(e.max_m, d);
    ++e.samples;
  }
  if (e.samples > 0) {
    e.rms_m = std::sqrt(sum_sq / e.samples);
    e.heading_rms_rad = std::sqrt(heading_sq / e.samples);
  }
  return e;
}

void plot_wheel_torques(const Trace& trace, double plan_offset, double mission_end,
                        double torque_limit, const std::string& title,
                        const std::filesystem::path& out) {
  core::TimeChart chart;
  chart.title = title;
  chart.x_label = "plan time [s]";
  chart.y_label = "wheel torque [N m]";
  const auto wheel = [](const char* name, core::ChartColour colour, bool dashed) {
    core::ChartSeries s;
    s.name = name;
    s.colour = colour;
    s.dashed = dashed;
    return s;
  };
  chart.series = {wheel("left robot, left wheel", core::kLeftRobotColour, false),
                  wheel("left robot, right wheel", core::kLeftRobotColour, true),
                  wheel("right robot, left wheel", core::kRightRobotColour, false),
                  wheel("right robot, right wheel", core::kRightRobotColour, true)};
  for (const TraceSample& s : trace.samples) {
    const double plan_time = s.t - plan_offset;
    if (plan_time < 0 || plan_time > mission_end) continue;
    const double torques[] = {s.left_wheel_torque[0], s.left_wheel_torque[1],
                              s.right_wheel_torque[0], s.right_wheel_torque[1]};
    for (int k = 0; k < 4; ++k) {
      chart.series[k].t.push_back(plan_time);
      chart.series[k].value.push_back(torques[k]);
    }
  }
  chart.limits = {{"controller saturation (torque_limit)", torque_limit}, {"", -torque_limit}};
  core::plot_time_chart(chart, out);
}

std::vector<std::vector<core::Vec2>> net_shapes(const Trace& trace, double plan_offset,
                                                double mission_end, double every_s) {
  std::vector<std::vector<core::Vec2>> out;
  double next = 0;
  const TraceSample *last = nullptr, *drawn = nullptr;
  for (const TraceSample& s : trace.samples) {
    const double plan_time = s.t - plan_offset;
    if (plan_time < 0 || plan_time > mission_end) continue;
    last = &s;
    if (plan_time + 1e-9 < next) continue;
    out.push_back(s.net);
    drawn = &s;
    while (next <= plan_time + 1e-9) next += every_s;
  }
  if (last != drawn) out.push_back(last->net);  // the net where the mission ended
  return out;
}

core::Plan executed_plan(const Trace& trace, const core::Plan& planned, double plan_offset,
                         double mission_end) {
  core::Plan p;
  p.scenario = planned.scenario;
  p.status = planned.status;
  p.net_length = planned.net_length;
  p.d_min = planned.d_min;
  p.d_rest = planned.d_rest;
  p.step_time = planned.step_time;
  p.feasible = planned.feasible;
  double next = 0;
  for (const auto& s : trace.samples) {
    const double plan_time = s.t - plan_offset;
    if (plan_time < next - 1e-9 || plan_time > mission_end) continue;
    p.left.push_back({plan_time, s.left.x, s.left.y, s.left.phi});
    p.right.push_back({plan_time, s.right.x, s.right.y, s.right.phi});
    next += planned.step_time;
    while (next < plan_time) next += planned.step_time;
  }
  return p;
}

core::Plan driven_at_plan_points(const Trace& trace, const core::Plan& sent, double plan_offset) {
  core::Plan p = sent;
  p.left.clear();
  p.right.clear();
  p.violations.clear();
  const auto& s = trace.samples;
  std::size_t k = 0;  // the points come in time order: the trace is walked once
  const std::size_t n = std::min(sent.left.size(), sent.right.size());
  for (std::size_t i = 0; i < n && s.size() >= 2; ++i) {
    const double t = sent.left[i].t + plan_offset;
    if (t < s.front().t) continue;
    if (t > s.back().t) break;
    while (k + 2 < s.size() && s[k + 1].t < t) ++k;
    const double span = s[k + 1].t - s[k].t;
    const double u = span > 0 ? std::clamp((t - s[k].t) / span, 0.0, 1.0) : 0.0;
    const core::Pose2 l = core::interpolate(s[k].left, s[k + 1].left, u);
    const core::Pose2 r = core::interpolate(s[k].right, s[k + 1].right, u);
    p.left.push_back({sent.left[i].t, l.x, l.y, l.phi});
    p.right.push_back({sent.right[i].t, r.x, r.y, r.phi});
  }
  return p;
}

}  // namespace duo::cli::demo
