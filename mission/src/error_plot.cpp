#include "duo/mission/error_plot.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "duo/core/chart.hpp"

namespace duo::mission {
namespace {

core::ChartSeries series(const char* name, const RobotTrack& track, core::ChartColour colour) {
  core::ChartSeries s;
  s.name =
      fmt::format("{}: rms {:.3f} m, max {:.3f} m", name, track.summary.rms_m, track.summary.max_m);
  s.colour = colour;
  for (const auto& e : track.errors) {
    s.t.push_back(e.t);
    s.value.push_back(e.error);
  }
  return s;
}

}  // namespace

void plot_tracking_error(const RobotTrack& left, const RobotTrack& right,
                         const std::filesystem::path& out, const std::string& title) {
  core::TimeChart chart;
  chart.title = title;
  chart.x_label = "plan time [s]";
  chart.y_label = "tracking error [m]";
  chart.y_from_zero = true;
  chart.series = {series("left", left, core::kLeftRobotColour),
                  series("right", right, core::kRightRobotColour)};
  try {
    core::plot_time_chart(chart, out);
  } catch (const core::PlotError& e) {
    throw std::runtime_error("tracking-error plot: " + std::string(e.what()));
  }
}

}  // namespace duo::mission
