#pragma once
// Real-time scheduling for the 500 Hz loop: on a loaded 2-core machine a SCHED_OTHER thread
// wakes up milliseconds late; SCHED_FIFO keeps the period within tens of microseconds.

#include <string>

namespace duo::hardware_bridge {

//! Puts the calling thread under SCHED_FIFO at `priority` (1..99); 0 leaves it as it is.
//! Returns an empty string on success, else why not (e.g. no CAP_SYS_NICE / RLIMIT_RTPRIO).
std::string set_realtime_priority(int priority);

}  // namespace duo::hardware_bridge
