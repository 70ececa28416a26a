#pragma once
// A message's content without its C++ type: what `duo topic echo` decodes a sample into and
// `duo topic pub` builds from YAML, shaped by a Schema (schema.hpp). DDS-free.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "duo/message/schema.hpp"

namespace duo::message {

struct Value;
//! The elements of an array or a sequence.
using List = std::vector<Value>;
//! A nested message's fields, in its schema's order, each with its name.
using Fields = std::vector<std::pair<std::string, Value>>;

//! Signed integers (int8..int64) as std::int64_t; unsigned ones, byte and char as
//! std::uint64_t; float32 and float64 as double.
struct Value {
  std::variant<bool, std::int64_t, std::uint64_t, double, std::string, List, Fields> data;

  const List& list() const { return std::get<List>(data); }
  const Fields& fields() const { return std::get<Fields>(data); }
  List& list() { return std::get<List>(data); }
  Fields& fields() { return std::get<Fields>(data); }
  //! The field `name` of a message value; nullptr when it has none.
  const Value* field(const std::string& name) const;
  Value* field(const std::string& name);
};

//! A message of `schema` as a default-constructed one is: numbers 0, bools false, strings
//! empty, arrays at their length, sequences empty (what `ros2 topic pub` starts from).
Value default_value(const Schema& schema);
//! One element of `field` at its default.
Value default_element(const Field& field);

}  // namespace duo::message
