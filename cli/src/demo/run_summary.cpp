#include "run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace duo::cli::demo {
namespace {

double worse_rms(const duo::mission::MissionReport& r) {
  return std::max(r.left.rms_m, r.right.rms_m);
}

std::string seconds_list(const std::vector<double>& v) {
  if (v.empty()) return "-";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (v.size() == 1) return fmt::format("{:.1f} s", *lo);
  return fmt::format("{:.1f}-{:.1f} s", *lo, *hi);
}

}  // namespace

RunSpread run_spread(const std::vector<core::Trajectory>& runs) {
  RunSpread s;
  if (runs.empty()) return s;
  std::size_t n = runs.front().size();
  for (const auto& r : runs) n = std::min(n, r.size());
  for (std::size_t i = 0; i < n; ++i) {
    core::Vec2 mean = core::Vec2::Zero();
    for (const auto& r : runs) mean += core::Vec2(r[i].x, r[i].y);
    mean /= static_cast<double>(runs.size());
    double radius = 0;
    for (const auto& r : runs)
      radius = std::max(radius, (core::Vec2(r[i].x, r[i].y) - mean).norm());
    s.mean.push_back(mean);
    s.radius.push_back(radius);
  }
  return s;
}

std::vector<ControllerSummary> summarise(const std::vector<RunRecord>& runs) {
  std::vector<ControllerSummary> out;
  for (const RunRecord& run : runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const ControllerSummary& s) {
      return s.controller == run.controller;
    });
    if (it == out.end()) {
      out.push_back({});
      it = out.end() - 1;
      it->controller = run.controller;
    }
    ControllerSummary& s = *it;
    const auto& r = run.report;
    const int delivered = r.objects ? r.objects->delivered : 0;
    if (s.runs == 0) {
      s.delivered_min = s.delivered_max = delivered;
    } else {
      s.delivered_min = std::min(s.delivered_min, delivered);
      s.delivered_max = std::max(s.delivered_max, delivered);
    }
    if (r.objects) s.objects_total = r.objects->total;
    ++s.runs;
    if (r.success) {
      ++s.succeeded;
    } else {
      s.time_to_failure_s.push_back(r.duration_s);
    }
    if (r.collisions) {
      s.robot_robot += r.collisions->robot_robot;
      s.robot_obstacle += r.collisions->robot_obstacle;
    }
    s.tracking_rms_m += (worse_rms(r) - s.tracking_rms_m) / s.runs;  // running mean
    s.tracking_max_m = std::max({s.tracking_max_m, r.left.max_m, r.right.max_m});
  }
  return out;
}

std::string summary_table(const std::vector<ControllerSummary>& summaries) {
  std::string t =
      fmt::format("{:<10} {:>9} {:>12} {:>10} {:>13} {:>13}  {}\n", "controller", "succeeded",
                  "delivered", "contacts", "tracking rms", "tracking max", "time to failure");
  for (const ControllerSummary& s : summaries) {
    const std::string delivered =
        s.delivered_min == s.delivered_max
            ? fmt::format("{}/{}", s.delivered_min, s.objects_total)
            : fmt::format("{}-{}/{}", s.delivered_min, s.delivered_max, s.objects_total);
    t += fmt::format("{:<10} {:>9} {:>12} {:>10} {:>11.3f} m {:>11.3f} m  {}\n", s.controller,
                     fmt::format("{}/{}", s.succeeded, s.runs), delivered,
                     s.robot_robot + s.robot_obstacle, s.tracking_rms_m, s.tracking_max_m,
                     seconds_list(s.time_to_failure_s));
  }
  return t;
}

std::string summary_to_json(const std::vector<RunRecord>& runs,
                            const std::vector<ControllerSummary>& summaries) {
  nlohmann::ordered_json j;
  if (!runs.empty()) {
    const auto& r = runs.front().report;
    j["scenario"] = r.scenario;
    j["net_length"] = r.net_length;
    j["plan"] = {{"status", core::to_string(r.plan_status)},
                 {"N", r.plan_N},
                 {"cost_total", r.plan_cost_total},
                 {"planning_s", r.planning_s}};
  }
  j["runs"] = nlohmann::ordered_json::array();
  for (const RunRecord& run : runs) {
    const auto& r = run.report;
    nlohmann::ordered_json e;
    e["controller"] = run.controller;
    e["run"] = run.run;
    e["dir"] = run.dir;
    e["success"] = r.success;
    e["duration_s"] = r.duration_s;
    e["delivered"] = r.objects ? nlohmann::ordered_json(r.objects->delivered) : nullptr;
    e["tracking_rms_m"] = worse_rms(r);
    e["tracking_max_m"] = std::max(r.left.max_m, r.right.max_m);
    e["executed_cost_total"] = r.executed_cost ? nlohmann::ordered_json(r.executed_cost->total)
                                               : nlohmann::ordered_json(nullptr);
    e["failure"] = r.failures.empty() ? nlohmann::ordered_json(nullptr)
                                      : nlohmann::ordered_json(r.failures.front());
    j["runs"].push_back(e);
  }
  j["controllers"] = nlohmann::ordered_json::array();
  for (const ControllerSummary& s : summaries) {
    j["controllers"].push_back(
        {{"controller", s.controller},
         {"runs", s.runs},
         {"succeeded", s.succeeded},
         {"objects_total", s.objects_total},
         {"delivered_min", s.delivered_min},
         {"delivered_max", s.delivered_max},
         {"collisions", {{"robot_robot", s.robot_robot}, {"robot_obstacle", s.robot_obstacle}}},
         {"tracking_rms_m", s.tracking_rms_m},
         {"tracking_max_m", s.tracking_max_m},
         {"time_to_failure_s", s.time_to_failure_s}});
  }
  return j.dump(2) + "\n";
}

void save_summary(const std::vector<RunRecord>& runs,
                  const std::vector<ControllerSummary>& summaries,
                  const std::filesystem::path& file) {
  std::ofstream out(file);
  out << summary_to_json(runs, summaries);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the summary");
}

}  // namespace duo::cli::demo
