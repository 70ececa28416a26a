#pragma once
// MRAC's estimates of the load against plan time, as the controllers published them: the
// payload mass the robot carries and the drag it feels, the objects gathering in the net
// (the paper's Sec. IV-D). Two charts (core::plot_time_chart), PNG or SVG by the extension.

#include <filesystem>
#include <string>
#include <vector>

#include "duo/core/chart.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::mission {

//! A marker ("3 in net") at each plan time of plan `plan_id` where the number of objects in
//! the net changed, from an empty net at the start; samples with the count unknown (-1, no
//! simulator) give none.
std::vector<core::ChartMarker> objects_in_net_markers(const std::vector<EstimateSample>& samples,
                                                      unsigned plan_id);

//! Draws both robots' `payload_kg` to `payload_out` and `drag_n` to `drag_out`, keeping
//! only the samples of plan `plan_id` from its start (plan_time >= 0), with the objects in the
//! net marked where their number changed (objects_in_net_markers, from the left robot's
//! samples, or the right's when there are none). Throws
//! std::runtime_error naming the chart when a file cannot be written.
void plot_estimates(const std::vector<EstimateSample>& left,
                    const std::vector<EstimateSample>& right, unsigned plan_id,
                    const std::string& title, const std::filesystem::path& payload_out,
                    const std::filesystem::path& drag_out);

}  // namespace duo::mission
