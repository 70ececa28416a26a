#pragma once
// `duo topic pub`'s message from YAML, as `ros2 topic pub` reads it: a mapping of the fields to
// set (nested mappings for nested messages, lists for arrays and sequences); a field not given
// keeps its default. DDS-free.
//
// Two things vary per message sent, as in ros2: a builtin_interfaces/Time field given as `now`
// (or a std_msgs/Header given as `auto`: its stamp) is the send time of each message; and an
// unsigned integer field named `seq` that the YAML does not give is the message's number, 1 for
// the first, so a published duo_msgs/WheelTorque counts up as the controller's commands do.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {

//! What read_message() refuses: bad YAML, a field that does not exist, a value of the wrong
//! type or shape. One line naming the path and what was expected, e.g.
//! "pose.position.x: expected a float64, got 'abc'".
class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Steps from a message value's root to a field: an index into a message's Fields or a List.
using ValuePath = std::vector<std::size_t>;

//! A message read from YAML, and its fields that change per message sent.
struct MessageTemplate {
  const Schema* schema{nullptr};
  Value value;
  std::vector<ValuePath> now;  // builtin_interfaces/Time fields to stamp with the send time
  std::vector<ValuePath> seq;  // `seq` fields to number

  //! Message number `n` (1, 2, ...) sent at `sec`.`nanosec` (wall clock, as a Time).
  Value make(std::uint64_t n, std::int32_t sec, std::uint32_t nanosec) const;
};

//! `yaml` (a mapping, or empty for all defaults) as a message of `schema`. Throws YamlError.
MessageTemplate read_message(const Schema& schema, std::string_view yaml);

//! `value` on one line as flow YAML that read_message() reads back to the same value:
//! "{header: {stamp: {sec: 1, nanosec: 0}, frame_id: 'map'}, pose: {...}}" (`duo topic pub`'s
//! "publishing #N:" line).
std::string flow_yaml(const Value& value);

//! A TYPE argument as ros2 takes it: "duo_msgs/msg/WheelTorque", the short
//! "duo_msgs/WheelTorque", or the DDS name "duo_msgs::msg::dds_::WheelTorque_"; nullptr when
//! it is not one of our types.
const Schema* find_message_type(std::string_view name);

}  // namespace duo::message
