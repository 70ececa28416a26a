#pragma once
// The statuses the robots publish, taken into a RobotView as they arrive: one reading of
// bridge_status, controller_status and localizer_status (and of a clock exchange) for `duo mission`
// (monitor.cpp) and `duo status` (cmd_status.cpp). Each is called on a DDS thread under its
// caller's lock.

#include <string>

#include "duo/mission/phase.hpp"
#include "duo/mission/preflight.hpp"
#include "duo/mission/robot_view.hpp"
#include "duo/msgs/all.hpp"
#include "duo/services/clock_sync.hpp"

namespace duo::cli::mission {

//! Takes `m`, heard at `heard` (steady clock [s]), into `r`, the view of robot `robot`. A state
//! this build does not know leaves the parsed state empty and is logged once per new text.
void take_bridge_status(const duo_msgs::msg::BridgeStatus& m, const std::string& robot,
                        duo::mission::RobotView& r, double heard);
void take_controller_status(const duo_msgs::msg::ControllerStatus& m, const std::string& robot,
                            duo::mission::RobotView& r, double heard);
void take_localizer_status(const duo_msgs::msg::LocalizerStatus& m, duo::mission::RobotView& r,
                           double heard);
//! One agent's clock exchange ("bridge-left"), as the preflight and `duo status` read it.
duo::mission::ClockReading clock_reading_of(const std::string& agent,
                                            const services::ClockEstimate& e);
//! A /duo/mission sample; a state this build does not know reads as failed, naming it.
duo::mission::MissionProgress mission_progress_of(const duo_msgs::msg::MissionState& m);

}  // namespace duo::cli::mission
