#pragma once
// Real-time scheduling for the simulator's own threads (the emulated servos' answering threads
// and the paced physics loop), as the bridge and the controller do for theirs. Where the
// system refuses it, the simulator says so once and runs on with normal scheduling.

#include <string_view>

namespace duo::sim {

//! Puts the calling thread under SCHED_FIFO at `priority` (1..99; 0 leaves it as it is).
//! A refusal is logged once per process, naming `thread` and why. Returns true when the
//! thread now runs at that priority.
bool enter_realtime(int priority, std::string_view thread);

//! Back to normal scheduling (SCHED_OTHER) for the calling thread, e.g. after its paced loop.
void leave_realtime();

}  // namespace duo::sim
