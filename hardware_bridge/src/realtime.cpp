#include "duo/hardware_bridge/realtime.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace duo::hardware_bridge {

std::string set_realtime_priority(int priority) {
  if (priority == 0) return {};
  if (priority < 1 || priority > 99)
    return "priority " + std::to_string(priority) + " not in 1..99";
  sched_param param{};
  param.sched_priority = priority;
  const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (e != 0) return std::strerror(e);
  return {};
}

}  // namespace duo::hardware_bridge
