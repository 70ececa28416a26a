#pragma once
// The tracking error of both robots against plan time (core::plot_time_chart, PNG or SVG by
// the extension): what the report's tracking numbers summarise, and where along the plan the
// error grew.

#include <filesystem>
#include <string>

#include "duo/mission/tracking.hpp"

namespace duo::mission {

//! Draws both robots' error series on one chart. Throws std::runtime_error naming the file
//! when it cannot be written.
void plot_tracking_error(const RobotTrack& left, const RobotTrack& right,
                         const std::filesystem::path& out, const std::string& title);

}  // namespace duo::mission
