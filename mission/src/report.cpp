#include "duo/mission/report.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "duo/common/input.hpp"

namespace duo::mission {

int delivered_objects(const std::vector<core::Vec2>& objects, const core::Vec2& goal_left,
                      const core::Vec2& goal_right, double net_length) {
  const core::Vec2 mid = 0.5 * (goal_left + goal_right);
  return static_cast<int>(std::count_if(objects.begin(), objects.end(), [&](const core::Vec2& o) {
    return (o - mid).norm() <= net_length;
  }));
}

std::string report_to_json(const MissionReport& r) {
  // ordered_json keeps cli.md's order of the fields, so the file reads as the spec does.
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["success"] = r.success;
  j["net_length"] = r.net_length;
  j["duration_s"] = r.duration_s;
  if (r.objects) {
    j["objects"] = {{"total", r.objects->total}, {"delivered", r.objects->delivered}};
  } else {
    j["objects"] = nullptr;
  }
  if (r.collisions) {
    j["collisions"] = {{"robot_robot", r.collisions->robot_robot},
                       {"robot_obstacle", r.collisions->robot_obstacle}};
  } else {
    j["collisions"] = nullptr;
  }
  j["tracking"] = {{"left", {{"rms_m", r.left.rms_m}, {"max_m", r.left.max_m}}},
                   {"right", {{"rms_m", r.right.rms_m}, {"max_m", r.right.max_m}}}};
  j["plan"] = {{"status", core::to_string(r.plan_status)},
               {"N", r.plan_N},
               {"cost_total", r.plan_cost_total},
               {"planning_s", r.planning_s}};
  j["processes"] = nlohmann::ordered_json::array();
  for (const auto& p : r.processes) {
    j["processes"].push_back({{"name", p.name}, {"exit", p.exit}, {"max_rss_mb", p.max_rss_mb}});
  }
  j["plan_id"] = r.plan_id;
  j["failures"] = r.failures;
  if (r.pacing) {
    j["pacing"] = {{"planned_s", r.pacing->planned_s},
                   {"paced_s", r.pacing->paced_s},
                   {"slowed_steps", r.pacing->slowed_steps}};
  }
  if (r.planned_cost || r.executed_cost) {
    const auto terms = [](const std::optional<core::CostTerms>& c) {
      if (!c) return nlohmann::ordered_json(nullptr);
      return nlohmann::ordered_json{{"total", c->total},
                                    {"smooth", c->smooth},
                                    {"dist", c->dist},
                                    {"obs", c->obs},
                                    {"expansion", c->expansion}};
    };
    j["costs"] = {{"planned", terms(r.planned_cost)}, {"executed", terms(r.executed_cost)}};
  }
  if (r.localisation) {
    const auto accuracy = [](const LocalisationAccuracy& a) {
      return nlohmann::ordered_json{
          {"rms_m", a.rms_m}, {"max_m", a.max_m}, {"heading_rms_rad", a.heading_rms_rad}};
    };
    j["localisation"] = {{"left", accuracy(r.localisation->first)},
                         {"right", accuracy(r.localisation->second)}};
  }
  return j.dump(2) + "\n";
}

void save_report(const MissionReport& report, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << report_to_json(report);
  if (!out) throw std::runtime_error(input::path_message(file, "cannot write the report"));
}

}  // namespace duo::mission
