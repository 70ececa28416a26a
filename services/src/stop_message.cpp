#include "duo/services/stop_message.hpp"

#include <chrono>

#include "duo/services/time.hpp"

namespace duo::services {

common::StopCommand to_stop_command(const duo_msgs::msg::Stop& m) {
  const auto since_epoch = from_stamp(m.stamp()).time_since_epoch();
  return {std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count(), m.who(),
          m.why(), m.engage(), m.robot()};
}

duo_msgs::msg::Stop to_stop_message(const common::StopCommand& c) {
  duo_msgs::msg::Stop m;
  m.stamp() = to_stamp(std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::nanoseconds(c.stamp_ns))));
  m.who(c.who);
  m.why(c.why);
  m.engage(c.engage);
  m.robot(c.robot);
  return m;
}

}  // namespace duo::services
