#pragma once
// Decoded messages as `ros2 topic echo` (Humble) prints them: rosidl_runtime_py's
// message_to_yaml (PyYAML block style, ros2's ordered fields) or message_to_csv, with its
// --no-arr abbreviations and --truncate-length, and --field's sub-value. DDS-free.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {

struct PrintOptions {
  bool no_arr{false};  // arrays and sequences as '<array type: double[36]>'
  //! Strings and lists longer than this are cut there and end in '...' (ros2's default 128);
  //! nullopt: printed whole (ros2's --full-length).
  std::optional<std::size_t> truncate_length{128};
};

//! The YAML of a message (each line ends in '\n', no '---'): message_to_yaml.
std::string to_yaml(const Value& message, const Schema& schema, const PrintOptions& options);
//! One line of comma-separated values, no '\n': message_to_csv.
std::string to_csv(const Value& message, const Schema& schema, const PrintOptions& options);

//! A --field path checked against a type: the names from its root and what they lead to.
struct FieldPath {
  std::vector<std::string> names;
  const Field* field{nullptr};    // the last one; nullptr: the path is empty (whole message)
  const Schema* schema{nullptr};  // the type the path starts from
  //! The message type it leads to, when it leads to a single nested message; else nullptr.
  const Schema* message() const;
};
//! Parses "pose.pose.position" as ros2 does (split on '.', empty parts dropped) and checks every
//! part is a field of the message before it. On failure the one line that says why, naming the
//! path and listing the fields it could have named.
std::variant<FieldPath, std::string> resolve_field_path(const Schema& schema,
                                                        std::string_view path);
//! The sub-value `path` leads to in `message` (a message of path.schema).
const Value& select(const Value& message, const FieldPath& path);

//! What `ros2 topic echo` prints for one message, '---' line (YAML) or '\n' (CSV) included: for
//! a field that is not a message, Python's str() of it (lists as Python prints a list).
std::string echo_text(const Value& message, const FieldPath& path, bool csv,
                      const PrintOptions& options);

}  // namespace duo::message
