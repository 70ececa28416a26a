#pragma once
// /duo/stop's message and the latch's command (duo/common/stop_latch.hpp), one way each: every
// holder of a latched stop (bridge, controller) and every reader of stops (the mission client)
// converts through here.

#include "duo/common/stop_latch.hpp"
#include "duo/msgs/all.hpp"

namespace duo::services {

//! The command a Stop message carries, its stamp in nanoseconds since the epoch.
common::StopCommand to_stop_command(const duo_msgs::msg::Stop& m);
//! The Stop message of a command (a relay, as the latch gives it).
duo_msgs::msg::Stop to_stop_message(const common::StopCommand& c);

}  // namespace duo::services
