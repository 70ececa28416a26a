#include "duo/sim/realtime_threads.hpp"

#include <pthread.h>
#include <sched.h>

#include <atomic>

#include "duo/common/log.hpp"
#include "duo/hardware_bridge/realtime.hpp"

namespace duo::sim {

bool enter_realtime(int priority, std::string_view thread) {
  if (priority == 0) return false;
  const std::string why = hardware_bridge::set_realtime_priority(priority);
  if (why.empty()) return true;
  // Three threads ask (two servo pairs and the physics); one line says it for all of them.
  static std::atomic<bool> warned{false};
  if (!warned.exchange(true)) {
    log::get("sim")->warn(
        "SCHED_FIFO {} refused for the {} thread ({}): the simulator runs with normal "
        "scheduling, so on a loaded machine its servos may answer late",
        priority, thread, why);
  }
  return false;
}

void leave_realtime() {
  sched_param param{};
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
}

}  // namespace duo::sim
