#include "duo/message/printer.hpp"

#include <fmt/format.h>

#include "duo/message/scalar_text.hpp"

namespace duo::message {
namespace {

// rosidl_runtime_py names elements by their IDL type (ROS 2 turns float64 into double, bool into
// boolean, byte into octet and char into uint8 when it converts a .msg to IDL).
std::string idl_type_name(const Field& f) {
  if (f.nested) return f.nested->ros_name;
  switch (*f.primitive) {
    case Primitive::kBool:
      return "boolean";
    case Primitive::kByte:
      return "octet";
    case Primitive::kChar:
      return "uint8";
    case Primitive::kFloat32:
      return "float";
    case Primitive::kFloat64:
      return "double";
    default:
      return std::string(primitive_name(*f.primitive));
  }
}

// rosidl_runtime_py's __abbreviate_array_info (what --no-arr prints instead of a list).
std::string abbreviation(const Field& f, std::size_t length) {
  if (f.shape == Field::Shape::kArray) {
    return fmt::format("<array type: {}[{}]>", idl_type_name(f), f.size);
  }
  if (f.size > 0) {
    return fmt::format("<sequence type: {}[{}], length: {}>", idl_type_name(f), f.size, length);
  }
  return fmt::format("<sequence type: {}, length: {}>", idl_type_name(f), length);
}

// A string as _convert_value / to_string leave it: cut at the truncate length, then '...'.
std::string truncated(const std::string& s, const PrintOptions& o) {
  if (o.truncate_length && python_length(s) > *o.truncate_length) {
    return std::string(python_prefix(s, *o.truncate_length)) + "...";
  }
  return s;
}

// Python's str() of a primitive value (what print() and message_to_csv write).
std::string python_str(const Value& v) {
  if (const auto* b = std::get_if<bool>(&v.data)) return *b ? "True" : "False";
  if (const auto* i = std::get_if<std::int64_t>(&v.data)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v.data)) return std::to_string(*u);
  if (const auto* d = std::get_if<double>(&v.data)) return python_float(*d);
  if (const auto* s = std::get_if<std::string>(&v.data)) return *s;
  return "";
}

class Yaml {
 public:
  explicit Yaml(const PrintOptions& o) : o_(o) {}

  // A mapping of `schema`'s fields, keys at column `indent`; with `inline_first` its first key
  // continues the current line (a sequence item's "- ").
  void mapping(const Value& message, const Schema& schema, int indent, bool inline_first) {
    const Fields& values = message.fields();
    for (std::size_t i = 0; i < schema.fields.size(); ++i) {
      const Field& f = schema.fields[i];
      if (i > 0 || !inline_first) pad(indent);
      out_ += f.name + ":";
      field_value(values[i].second, f, indent);
    }
  }

  // A list as a block sequence: PyYAML does not indent a sequence inside a mapping.
  void sequence(const List& list, const Field& f, int indent) {
    const std::size_t shown =
        o_.truncate_length ? std::min(list.size(), *o_.truncate_length) : list.size();
    for (std::size_t i = 0; i < shown; ++i) {
      pad(indent);
      out_ += "- ";
      if (f.nested) {
        mapping(list[i], *f.nested, indent + 2, true);
      } else {
        out_ += scalar(list[i], indent) + "\n";
      }
    }
    if (shown < list.size()) {
      pad(indent);
      out_ += "- '...'\n";
    }
  }

  std::string take() { return std::move(out_); }

 private:
  void field_value(const Value& v, const Field& f, int indent) {
    if (f.shape != Field::Shape::kSingle) {
      const List& list = v.list();
      if (o_.no_arr) {
        out_ += " " + yaml_string(abbreviation(f, list.size()), indent) + "\n";
      } else if (list.empty()) {
        out_ += " []\n";
      } else {
        out_ += "\n";
        sequence(list, f, indent);
      }
    } else if (f.nested) {
      out_ += "\n";
      mapping(v, *f.nested, indent + 2, false);
    } else {
      out_ += " " + scalar(v, indent) + "\n";
    }
  }

  std::string scalar(const Value& v, int indent) const {
    if (const auto* b = std::get_if<bool>(&v.data)) return *b ? "true" : "false";
    if (const auto* d = std::get_if<double>(&v.data)) return yaml_float(*d);
    if (const auto* s = std::get_if<std::string>(&v.data)) {
      // PyYAML indents a scalar's continuation lines one step past its key's column.
      return yaml_string(truncated(*s, o_), indent + 2);
    }
    return python_str(v);
  }

  void pad(int indent) { out_.append(static_cast<std::size_t>(indent), ' '); }

  const PrintOptions& o_;
  std::string out_;
};

std::string csv_value(const Value& v, const Field* f, const PrintOptions& o);

std::string csv_message(const Value& message, const Schema& schema, const PrintOptions& o) {
  std::string result;
  const Fields& values = message.fields();
  for (std::size_t i = 0; i < schema.fields.size(); ++i) {
    // As message_to_csv: a comma only once something was written (an empty first value
    // swallows the comma after it).
    if (!result.empty()) result += ',';
    result += csv_value(values[i].second, &schema.fields[i], o);
  }
  return result;
}

// message_to_csv's to_string of one element of `element` (the field, or the list it is in):
// a nested message flattened, a string cut at the truncate length, else Python's str().
std::string csv_element(const Value& v, const Field& element, const PrintOptions& o) {
  if (std::holds_alternative<Fields>(v.data)) return csv_message(v, *element.nested, o);
  if (const auto* s = std::get_if<std::string>(&v.data)) return truncated(*s, o);
  return python_str(v);
}

std::string csv_value(const Value& v, const Field* f, const PrintOptions& o) {
  if (f->shape == Field::Shape::kSingle) return csv_element(v, *f, o);
  const List& list = v.list();
  if (o.no_arr) return abbreviation(*f, list.size());
  std::string r;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!r.empty()) r += ',';
    if (o.truncate_length && i >= *o.truncate_length) {
      r += "...";
      break;
    }
    r += csv_element(list[i], *f, o);
  }
  return r;
}

// Python's str() of a list (print(msg.field) for --field): [1.0, 2.0], ['a', 'b'].
std::string python_list(const List& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i > 0) out += ", ";
    const auto* s = std::get_if<std::string>(&list[i].data);
    out += s ? python_repr(*s) : python_str(list[i]);
  }
  return out + "]";
}

std::string field_list(const Schema& schema) {
  std::string names;
  for (const auto& f : schema.fields) names += (names.empty() ? "" : ", ") + f.name;
  return names;
}

}  // namespace

std::string to_yaml(const Value& message, const Schema& schema, const PrintOptions& options) {
  Yaml yaml(options);
  yaml.mapping(message, schema, 0, false);
  return yaml.take();
}

std::string to_csv(const Value& message, const Schema& schema, const PrintOptions& options) {
  return csv_message(message, schema, options);
}

const Schema* FieldPath::message() const {
  if (!field) return schema;
  return field->nested && field->shape == Field::Shape::kSingle ? field->nested : nullptr;
}

std::variant<FieldPath, std::string> resolve_field_path(const Schema& schema,
                                                        std::string_view path) {
  FieldPath out;
  out.schema = &schema;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto dot = std::min(path.find('.', start), path.size());
    if (dot > start) out.names.emplace_back(path.substr(start, dot - start));
    start = dot + 1;
  }
  if (out.names.empty()) return fmt::format("--field '{}': names no field", path);
  const Schema* current = &schema;
  std::string walked;
  for (const auto& name : out.names) {
    if (!current) {
      return fmt::format("--field {}: {} is a {}, not a message with fields", path, walked,
                         out.field->type_text());
    }
    out.field = current->field(name);
    if (!out.field) {
      return fmt::format("--field {}: {}{} has no field '{}'; its fields: {}", path,
                         current->ros_name, walked.empty() ? "" : " (" + walked + ")", name,
                         field_list(*current));
    }
    walked += (walked.empty() ? "" : ".") + name;
    current = out.message();
  }
  return out;
}

const Value& select(const Value& message, const FieldPath& path) {
  const Value* v = &message;
  for (const auto& name : path.names) v = v->field(name);
  return *v;
}

std::string echo_text(const Value& message, const FieldPath& path, bool csv,
                      const PrintOptions& options) {
  const Value& v = select(message, path);
  if (const Schema* schema = path.message()) {
    return csv ? to_csv(v, *schema, options) + "\n" : to_yaml(v, *schema, options) + "---\n";
  }
  std::string text;
  if (path.field->shape == Field::Shape::kSingle) {
    text = python_str(v);
  } else if (path.field->nested) {
    // Python would print its messages' reprs; a list of messages reads better as YAML.
    Yaml yaml(options);
    yaml.sequence(v.list(), *path.field, 0);
    text = yaml.take();
    if (!text.empty()) text.pop_back();
    if (text.empty()) text = "[]";
  } else {
    text = python_list(v.list());
  }
  return text + (csv ? "\n" : "\n---\n");
}

}  // namespace duo::message
