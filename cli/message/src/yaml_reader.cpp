#include "duo/message/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace duo::message {
namespace {

constexpr std::string_view kTime = "builtin_interfaces/msg/Time";
constexpr std::string_view kHeader = "std_msgs/msg/Header";

struct Range {
  bool is_signed;
  std::int64_t min;
  std::uint64_t max;
};

std::optional<Range> integer_range(Primitive p) {
  switch (p) {
    case Primitive::kInt8:
      return Range{true, -128, 127};
    case Primitive::kInt16:
      return Range{true, -32768, 32767};
    case Primitive::kInt32:
      return Range{true, std::numeric_limits<std::int32_t>::min(),
                   std::numeric_limits<std::int32_t>::max()};
    case Primitive::kInt64:
      return Range{true, std::numeric_limits<std::int64_t>::min(),
                   std::numeric_limits<std::int64_t>::max()};
    case Primitive::kByte:
    case Primitive::kChar:
    case Primitive::kUint8:
      return Range{false, 0, 255};
    case Primitive::kUint16:
      return Range{false, 0, 65535};
    case Primitive::kUint32:
      return Range{false, 0, std::numeric_limits<std::uint32_t>::max()};
    case Primitive::kUint64:
      return Range{false, 0, std::numeric_limits<std::uint64_t>::max()};
    default:
      return std::nullopt;
  }
}

bool is_unsigned(Primitive p) {
  const auto r = integer_range(p);
  return r && !r->is_signed;
}

// A plain (unquoted) scalar: what YAML reads as a number or a boolean. A quoted one is text.
bool plain(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

std::string got(const YAML::Node& n) {
  if (n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'" + (plain(n) ? "" : " (quoted: text)");
}

// Decimal or 0x hexadecimal, with an optional sign; nullopt when the text is not an integer.
struct Integer {
  bool negative;
  std::uint64_t magnitude;
};
std::optional<Integer> parse_integer(std::string_view text) {
  Integer v{false, 0};
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    v.negative = text[0] == '-';
    text.remove_prefix(1);
  }
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    base = 16;
    text.remove_prefix(2);
  }
  if (text.empty()) return std::nullopt;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v.magnitude, base);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_float(std::string_view text) {
  bool negative = false;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  double x = 0;
  if (text == ".inf" || text == ".Inf" || text == ".INF") {
    x = std::numeric_limits<double>::infinity();
  } else if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    x = std::numeric_limits<double>::quiet_NaN();
  } else {
    if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '.')) {
      return std::nullopt;  // no "inf" or "nan" words: YAML spells them .inf and .nan
    }
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  }
  return negative ? -x : x;
}

class Reader {
 public:
  explicit Reader(MessageTemplate& out) : out_(out) {}

  // `node` is the YAML for a message of `schema` at `path` ("" the root); nullptr when the YAML
  // gives none of it (all defaults, its `seq` fields numbered).
  Value message(const Schema& schema, const YAML::Node* node, const std::string& path,
                ValuePath& at) {
    if (node && !node->IsMap() && !(node->IsNull() && path.empty())) {
      fail(path, "expected a mapping of the fields of " + schema.ros_name + ", got " + got(*node));
    }
    std::vector<bool> given(schema.fields.size(), false);
    if (node && node->IsMap()) {
      for (const auto& kv : *node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        const Field* f = schema.field(key);
        if (!f) {
          std::string names;
          for (const auto& field : schema.fields) names += (names.empty() ? "" : ", ") + field.name;
          fail(path, "no field '" + key + "' in " + schema.ros_name + " (fields: " + names + ")");
        }
        given[static_cast<std::size_t>(f - schema.fields.data())] = true;
      }
    }
    Fields fields;
    fields.reserve(schema.fields.size());
    for (std::size_t i = 0; i < schema.fields.size(); ++i) {
      const Field& f = schema.fields[i];
      const std::string p = path.empty() ? f.name : path + "." + f.name;
      at.push_back(i);
      if (given[i]) {
        const YAML::Node v = (*node)[f.name];
        fields.emplace_back(f.name, field(f, v, p, at));
      } else if (f.shape == Field::Shape::kSingle && f.nested) {
        fields.emplace_back(f.name, message(*f.nested, nullptr, p, at));
      } else {
        if (f.name == "seq" && f.shape == Field::Shape::kSingle && is_unsigned(*f.primitive)) {
          out_.seq.push_back(at);
        }
        fields.emplace_back(f.name, f.shape == Field::Shape::kArray
                                        ? Value{List(f.size, default_element(f))}
                                    : f.shape == Field::Shape::kSequence ? Value{List()}
                                                                         : default_element(f));
      }
      at.pop_back();
    }
    return {std::move(fields)};
  }

 private:
  Value field(const Field& f, const YAML::Node& node, const std::string& path, ValuePath& at) {
    if (f.shape == Field::Shape::kSingle) return element(f, node, path, at);
    const std::string type = f.type_text();
    if (!node.IsSequence()) fail(path, "expected a list (" + type + "), got " + got(node));
    if (f.shape == Field::Shape::kArray && node.size() != f.size) {
      fail(path, "expected exactly " + std::to_string(f.size) + " elements (" + type + "), got " +
                     std::to_string(node.size()));
    }
    if (f.shape == Field::Shape::kSequence && f.size != 0 && node.size() > f.size) {
      fail(path, "expected at most " + std::to_string(f.size) + " elements (" + type + "), got " +
                     std::to_string(node.size()));
    }
    List list;
    list.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      at.push_back(i);
      list.push_back(element(f, node[i], path + "[" + std::to_string(i) + "]", at));
      at.pop_back();
    }
    return {std::move(list)};
  }

  Value element(const Field& f, const YAML::Node& node, const std::string& path, ValuePath& at) {
    if (f.nested) {
      // ros2's keywords: a Time `now`, a Header `auto` (its stamp `now`), sent as the send time.
      const bool keyword = node.IsScalar() && !node.IsNull();
      if (keyword && f.nested->ros_name == kTime && node.Scalar() == "now") {
        out_.now.push_back(at);
        return default_value(*f.nested);
      }
      if (keyword && f.nested->ros_name == kHeader && node.Scalar() == "auto") {
        at.push_back(static_cast<std::size_t>(f.nested->field("stamp") - f.nested->fields.data()));
        out_.now.push_back(at);
        at.pop_back();
        return default_value(*f.nested);
      }
      if (!node.IsMap()) {
        std::string hint;
        if (f.nested->ros_name == kTime) hint = " or now";
        if (f.nested->ros_name == kHeader) hint = " or auto";
        fail(path, "expected a mapping of the fields of " + f.nested->ros_name + hint + ", got " +
                       got(node));
      }
      return message(*f.nested, &node, path, at);
    }
    const Primitive p = *f.primitive;
    const std::string expected =
        "expected a" +
        std::string(p == Primitive::kInt8 || p == Primitive::kInt16 || p == Primitive::kInt32 ||
                            p == Primitive::kInt64
                        ? "n "
                        : " ") +
        std::string(primitive_name(p));
    if (p == Primitive::kString) {
      if (!node.IsScalar() || node.IsNull()) fail(path, expected + ", got " + got(node));
      return {node.Scalar()};
    }
    const auto range = integer_range(p);
    const std::string wanted = range ? expected + " in [" + std::to_string(range->min) + ", " +
                                           std::to_string(range->max) + "]"
                                     : expected;
    if (!plain(node) || node.IsNull()) fail(path, wanted + ", got " + got(node));
    const std::string& text = node.Scalar();
    if (p == Primitive::kBool) {
      static const std::vector<std::string_view> yes{"true", "True", "TRUE", "yes", "Yes",
                                                     "YES",  "on",   "On",   "ON"};
      static const std::vector<std::string_view> no{"false", "False", "FALSE", "no", "No",
                                                    "NO",    "off",   "Off",   "OFF"};
      for (auto y : yes) {
        if (text == y) return {true};
      }
      for (auto n : no) {
        if (text == n) return {false};
      }
      fail(path, expected + " (true or false), got " + got(node));
    }
    if (p == Primitive::kFloat32 || p == Primitive::kFloat64) {
      const auto x = parse_float(text);
      if (!x) fail(path, expected + ", got " + got(node));
      if (p == Primitive::kFloat32 && std::isfinite(*x) &&
          std::fabs(*x) > std::numeric_limits<float>::max()) {
        fail(path, expected + " (at most 3.4e38 in magnitude), got " + got(node));
      }
      return {*x};
    }
    const Range r = *range;
    const auto n = parse_integer(text);
    if (!n) fail(path, wanted + ", got " + got(node));
    const std::uint64_t limit = !n->negative  ? r.max
                                : r.is_signed ? static_cast<std::uint64_t>(-(r.min + 1)) + 1
                                              : 0;
    if (n->magnitude > limit) fail(path, wanted + ", got " + got(node));
    if (r.is_signed) {
      return {n->negative ? static_cast<std::int64_t>(0 - n->magnitude)
                          : static_cast<std::int64_t>(n->magnitude)};
    }
    return {n->magnitude};
  }

  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw YamlError(path.empty() ? what : path + ": " + what);
  }

  MessageTemplate& out_;
};

Value& at_path(Value& root, const ValuePath& path) {
  Value* v = &root;
  for (const std::size_t i : path) {
    if (auto* fields = std::get_if<Fields>(&v->data)) {
      v = &(*fields)[i].second;
    } else {
      v = &v->list()[i];
    }
  }
  return *v;
}

}  // namespace

MessageTemplate read_message(const Schema& schema, std::string_view yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    // "yaml-cpp: error at line 1, column 7: end of map flow not found"
    throw YamlError("bad YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) +
                    ", column " + std::to_string(e.mark.column + 1) + ")");
  }
  MessageTemplate out;
  out.schema = &schema;
  ValuePath at;
  out.value = Reader(out).message(schema, &root, "", at);
  return out;
}

Value MessageTemplate::make(std::uint64_t n, std::int32_t sec, std::uint32_t nanosec) const {
  Value v = value;
  for (const auto& path : now) {
    Value& time = at_path(v, path);
    *time.field("sec") = Value{std::int64_t{sec}};
    *time.field("nanosec") = Value{std::uint64_t{nanosec}};
  }
  for (const auto& path : seq) at_path(v, path) = Value{n};
  return v;
}

std::string flow_yaml(const Value& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(std::uint64_t u) const { return std::to_string(u); }
    std::string operator()(double d) const {
      if (std::isnan(d)) return ".nan";
      if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
      char buffer[32];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, d).ptr;
      return std::string(buffer, end);
    }
    std::string operator()(const std::string& s) const {
      std::string out = "'";
      for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
      return out + "'";
    }
    std::string operator()(const List& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) {
        out += (i ? ", " : "") + std::visit(*this, list[i].data);
      }
      return out + "]";
    }
    std::string operator()(const Fields& fields) const {
      std::string out = "{";
      for (std::size_t i = 0; i < fields.size(); ++i) {
        out += (i ? ", " : "") + fields[i].first + ": " + std::visit(*this, fields[i].second.data);
      }
      return out + "}";
    }
  };
  return std::visit(Visitor{}, value.data);
}

const Schema* find_message_type(std::string_view name) {
  if (const Schema* s = find_schema(name)) return s;
  // "pkg/Type", as ros2 also takes it: "pkg/msg/Type".
  const auto slash = name.find('/');
  if (slash == std::string_view::npos || name.find('/', slash + 1) != std::string_view::npos) {
    return nullptr;
  }
  const std::string full =
      std::string(name.substr(0, slash)) + "/msg/" + std::string(name.substr(slash + 1));
  return find_schema(full);
}

}  // namespace duo::message
