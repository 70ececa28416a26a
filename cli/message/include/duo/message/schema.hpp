#pragma once
// The layout of every message type in our IDL, as `duo topic echo` and `duo topic pub` need it
// to read and write samples of a type they know only by its discovered name: one table for all
// types, parsed from the ROS 2 message definitions generated from idl/ (duo/mission/ros2msg.hpp),
// not a printer per type. DDS-free.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace duo::message {

//! A field's element when it is not a nested message (ROS 2's primitive types).
enum class Primitive {
  kBool,
  kByte,
  kChar,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
  kString,
};

//! The .msg spelling: "float64", "string", ...
std::string_view primitive_name(Primitive p);

struct Schema;

struct Field {
  enum class Shape {
    kSingle,
    kArray,     // T[N]: exactly `size` elements, no count on the wire
    kSequence,  // T[] (size 0) or T[<=N] (size N): a count, then the elements
  };
  std::string name;
  std::optional<Primitive> primitive;  // set for a primitive element
  const Schema* nested{nullptr};       // set for a nested message element
  Shape shape{Shape::kSingle};
  std::size_t size{0};

  //! The element's .msg type with its shape: "float64[36]", "geometry_msgs/PoseStamped[]".
  std::string type_text() const;
};

struct Schema {
  std::string dds_name;  // "geometry_msgs::msg::dds_::PoseStamped_"
  std::string ros_name;  // "geometry_msgs/msg/PoseStamped"
  std::vector<Field> fields;

  //! The field called `name`; nullptr when there is none.
  const Field* field(std::string_view name) const;
};

//! The schema of one of our types, named either way (DDS or ROS name); nullptr when the type
//! is not ours. The schemas live as long as the program.
const Schema* find_schema(std::string_view type_name);

//! Every type we know, in the order of idl/'s files.
const std::vector<const Schema*>& all_schemas();

}  // namespace duo::message
