#include "duo/message/schema.hpp"

#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "duo/mission/ros2msg.hpp"

namespace duo::message {
namespace {

struct Named {
  std::string_view name;
  Primitive primitive;
};

constexpr Named kPrimitives[] = {
    {"bool", Primitive::kBool},       {"byte", Primitive::kByte},
    {"char", Primitive::kChar},       {"int8", Primitive::kInt8},
    {"uint8", Primitive::kUint8},     {"int16", Primitive::kInt16},
    {"uint16", Primitive::kUint16},   {"int32", Primitive::kInt32},
    {"uint32", Primitive::kUint32},   {"int64", Primitive::kInt64},
    {"uint64", Primitive::kUint64},   {"float32", Primitive::kFloat32},
    {"float64", Primitive::kFloat64}, {"string", Primitive::kString},
};

// "duo_msgs/msg/ControllerStatus" -> "duo_msgs".
std::string package_of(const std::string& ros_name) {
  return ros_name.substr(0, ros_name.find('/'));
}

// "LoopStats" in package duo_msgs, or "builtin_interfaces/Time": the ROS name of the type.
std::string resolve(const std::string& type, const std::string& package) {
  const auto slash = type.find('/');
  if (slash == std::string::npos) return package + "/msg/" + type;
  return type.substr(0, slash) + "/msg/" + type.substr(slash + 1);
}

class Table {
 public:
  Table() {
    const auto& definitions = mission::all_message_definitions();
    // Two passes: a field may name a type whose definition comes later.
    for (const auto& d : definitions) {
      auto schema = std::make_unique<Schema>();
      schema->dds_name = d.dds_name;
      schema->ros_name = d.ros_name;
      by_ros_name_[d.ros_name] = schema.get();
      order_.push_back(schema.get());
      owned_.push_back(std::move(schema));
    }
    for (std::size_t i = 0; i < definitions.size(); ++i) parse(definitions[i], *owned_[i]);
  }

  const Schema* find(std::string_view name) const {
    for (const Schema* s : order_) {
      if (s->dds_name == name || s->ros_name == name) return s;
    }
    return nullptr;
  }
  const std::vector<const Schema*>& all() const { return order_; }

 private:
  // The generated definitions are ours (mission/tools/idl_to_ros2msg.cpp): a line this cannot
  // read is a bug in the generator or here, so it throws rather than skipping the field.
  void parse(const mission::MessageDefinition& d, Schema& schema) {
    std::istringstream in(d.fields);
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const auto space = line.find(' ');
      if (space == std::string::npos) fail(d, line);
      std::string type = line.substr(0, space);
      Field f;
      f.name = line.substr(space + 1);
      if (const auto bracket = type.find('['); bracket != std::string::npos) {
        const std::string shape = type.substr(bracket + 1, type.size() - bracket - 2);
        type.resize(bracket);
        if (shape.empty()) {
          f.shape = Field::Shape::kSequence;
        } else if (shape.rfind("<=", 0) == 0) {
          f.shape = Field::Shape::kSequence;
          f.size = std::stoul(shape.substr(2));
        } else {
          f.shape = Field::Shape::kArray;
          f.size = std::stoul(shape);
        }
      }
      for (const auto& p : kPrimitives) {
        if (p.name == type) f.primitive = p.primitive;
      }
      if (!f.primitive) {
        const auto it = by_ros_name_.find(resolve(type, package_of(d.ros_name)));
        if (it == by_ros_name_.end()) fail(d, line);
        f.nested = it->second;
      }
      schema.fields.push_back(std::move(f));
    }
  }

  [[noreturn]] static void fail(const mission::MessageDefinition& d, const std::string& line) {
    throw std::logic_error(d.ros_name + ": cannot read the field '" + line + "'");
  }

  std::vector<std::unique_ptr<Schema>> owned_;
  std::vector<const Schema*> order_;
  std::map<std::string, Schema*, std::less<>> by_ros_name_;
};

const Table& table() {
  static const Table t;
  return t;
}

}  // namespace

std::string_view primitive_name(Primitive p) {
  for (const auto& named : kPrimitives) {
    if (named.primitive == p) return named.name;
  }
  return "?";
}

std::string Field::type_text() const {
  std::string text;
  if (primitive) {
    text = std::string(primitive_name(*primitive));
  } else {
    // As the .msg files write a nested type: "pkg/Type".
    const auto first = nested->ros_name.find('/');
    const auto last = nested->ros_name.rfind('/');
    text = nested->ros_name.substr(0, first) + nested->ros_name.substr(last);
  }
  switch (shape) {
    case Shape::kSingle:
      return text;
    case Shape::kArray:
      return text + "[" + std::to_string(size) + "]";
    case Shape::kSequence:
      return text + (size == 0 ? "[]" : "[<=" + std::to_string(size) + "]");
  }
  return text;
}

const Field* Schema::field(std::string_view name) const {
  for (const auto& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

const Schema* find_schema(std::string_view type_name) { return table().find(type_name); }

const std::vector<const Schema*>& all_schemas() { return table().all(); }

}  // namespace duo::message
