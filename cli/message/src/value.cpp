#include "duo/message/value.hpp"

namespace duo::message {

const Value* Value::field(const std::string& name) const {
  const auto* f = std::get_if<Fields>(&data);
  if (!f) return nullptr;
  for (const auto& [n, v] : *f) {
    if (n == name) return &v;
  }
  return nullptr;
}

Value* Value::field(const std::string& name) {
  return const_cast<Value*>(static_cast<const Value&>(*this).field(name));
}

Value default_element(const Field& field) {
  if (field.nested) return default_value(*field.nested);
  switch (*field.primitive) {
    case Primitive::kBool:
      return {false};
    case Primitive::kInt8:
    case Primitive::kInt16:
    case Primitive::kInt32:
    case Primitive::kInt64:
      return {std::int64_t{0}};
    case Primitive::kByte:
    case Primitive::kChar:
    case Primitive::kUint8:
    case Primitive::kUint16:
    case Primitive::kUint32:
    case Primitive::kUint64:
      return {std::uint64_t{0}};
    case Primitive::kFloat32:
    case Primitive::kFloat64:
      return {0.0};
    case Primitive::kString:
      return {std::string()};
  }
  return {false};
}

Value default_value(const Schema& schema) {
  Fields fields;
  fields.reserve(schema.fields.size());
  for (const auto& f : schema.fields) {
    switch (f.shape) {
      case Field::Shape::kSingle:
        fields.emplace_back(f.name, default_element(f));
        break;
      case Field::Shape::kArray:
        fields.emplace_back(f.name, Value{List(f.size, default_element(f))});
        break;
      case Field::Shape::kSequence:
        fields.emplace_back(f.name, Value{List()});
        break;
    }
  }
  return {std::move(fields)};
}

}  // namespace duo::message
