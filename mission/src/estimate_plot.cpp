#include "duo/mission/estimate_plot.hpp"

#include <stdexcept>

#include "duo/core/chart.hpp"

namespace duo::mission {
namespace {

core::ChartSeries series(const char* name, const std::vector<EstimateSample>& samples,
                         unsigned plan_id, bool payload, core::ChartColour colour) {
  core::ChartSeries s;
  s.name = name;
  s.colour = colour;
  for (const EstimateSample& e : samples) {
    if (e.plan_id != plan_id || e.plan_time < 0) continue;
    s.t.push_back(e.plan_time);
    s.value.push_back(payload ? e.payload_kg : e.drag_n);
  }
  return s;
}

void draw(const std::vector<EstimateSample>& left, const std::vector<EstimateSample>& right,
          unsigned plan_id, bool payload, const std::string& title,
          const std::filesystem::path& out) {
  core::TimeChart chart;
  chart.title = title + (payload ? ": MRAC's payload estimate" : ": MRAC's drag estimate");
  chart.x_label = "plan time [s]";
  chart.y_label = payload ? "payload mass estimate [kg]" : "drag force estimate [N]";
  chart.series = {series("left robot", left, plan_id, payload, core::kLeftRobotColour),
                  series("right robot", right, plan_id, payload, core::kRightRobotColour)};
  chart.markers = objects_in_net_markers(left.empty() ? right : left, plan_id);
  chart.markers_name = "objects in the net";
  try {
    core::plot_time_chart(chart, out);
  } catch (const core::PlotError& e) {
    throw std::runtime_error(std::string(payload ? "payload" : "drag") +
                             " estimate plot: " + e.what());
  }
}

}  // namespace

std::vector<core::ChartMarker> objects_in_net_markers(const std::vector<EstimateSample>& samples,
                                                      unsigned plan_id) {
  std::vector<core::ChartMarker> out;
  int last = 0;  // a mission starts with an empty net: no marker until the first object
  for (const EstimateSample& e : samples) {
    if (e.plan_id != plan_id || e.plan_time < 0 || e.objects_in_net < 0) continue;
    if (e.objects_in_net != last) {
      out.push_back({e.plan_time, std::to_string(e.objects_in_net) + " in net"});
    }
    last = e.objects_in_net;
  }
  return out;
}

void plot_estimates(const std::vector<EstimateSample>& left,
                    const std::vector<EstimateSample>& right, unsigned plan_id,
                    const std::string& title, const std::filesystem::path& payload_out,
                    const std::filesystem::path& drag_out) {
  draw(left, right, plan_id, true, title, payload_out);
  draw(left, right, plan_id, false, title, drag_out);
}

}  // namespace duo::mission
