#include "report.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace duo::cli::demo {

std::string report_to_json(const DemoReport& r) {
  // ordered_json keeps cli.md's order of the fields, so the file reads as the spec does.
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["success"] = r.success;
  j["net_length"] = r.net_length;
  j["duration_s"] = r.duration_s;
  j["objects"] = {{"total", r.objects_total}, {"delivered", r.objects_delivered}};
  j["collisions"] = {{"robot_robot", r.robot_robot}, {"robot_obstacle", r.robot_obstacle}};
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
  j["failures"] = r.failures;
  return j.dump(2) + "\n";
}

void save_report(const DemoReport& report, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << report_to_json(report);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the report");
}

}  // namespace duo::cli::demo
