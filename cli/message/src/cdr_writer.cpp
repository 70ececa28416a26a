#include "duo/message/cdr_writer.hpp"

#include <bit>
#include <cstring>
#include <string>

namespace duo::message {
namespace {

constexpr std::size_t kHeader = 4;

class Writer {
 public:
  Writer() : out_{0x00, 0x01, 0x00, 0x00} {}

  std::vector<std::uint8_t> take() { return std::move(out_); }

  void message(const Schema& schema, const Value& value, const std::string& path) {
    const auto* fields = std::get_if<Fields>(&value.data);
    if (!fields || fields->size() != schema.fields.size()) {
      fail(path, "not a " + schema.ros_name + " message");
    }
    for (std::size_t i = 0; i < schema.fields.size(); ++i) {
      const Field& f = schema.fields[i];
      const auto& [name, v] = (*fields)[i];
      const std::string at = path.empty() ? f.name : path + "." + f.name;
      if (name != f.name) fail(at, "the value's field is '" + name + "'");
      field(f, v, at);
    }
  }

 private:
  void field(const Field& f, const Value& v, const std::string& path) {
    if (f.shape == Field::Shape::kSingle) return element(f, v, path);
    const auto* list = std::get_if<List>(&v.data);
    if (!list) fail(path, "not a list");
    if (f.shape == Field::Shape::kArray) {
      if (list->size() != f.size) {
        fail(path, std::to_string(list->size()) + " elements, an array of exactly " +
                       std::to_string(f.size));
      }
    } else {
      if (f.size != 0 && list->size() > f.size) {
        fail(path, std::to_string(list->size()) + " elements, at most " + std::to_string(f.size));
      }
      number<std::uint32_t>(static_cast<std::uint32_t>(list->size()));
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      element(f, (*list)[i], path + "[" + std::to_string(i) + "]");
    }
  }

  void element(const Field& f, const Value& v, const std::string& path) {
    if (f.nested) return message(*f.nested, v, path);
    switch (*f.primitive) {
      case Primitive::kBool:
        return number<std::uint8_t>(get<bool>(v, path) ? 1 : 0);
      case Primitive::kByte:
      case Primitive::kChar:
      case Primitive::kUint8:
        return number(static_cast<std::uint8_t>(get<std::uint64_t>(v, path)));
      case Primitive::kUint16:
        return number(static_cast<std::uint16_t>(get<std::uint64_t>(v, path)));
      case Primitive::kUint32:
        return number(static_cast<std::uint32_t>(get<std::uint64_t>(v, path)));
      case Primitive::kUint64:
        return number(get<std::uint64_t>(v, path));
      case Primitive::kInt8:
        return number(static_cast<std::int8_t>(get<std::int64_t>(v, path)));
      case Primitive::kInt16:
        return number(static_cast<std::int16_t>(get<std::int64_t>(v, path)));
      case Primitive::kInt32:
        return number(static_cast<std::int32_t>(get<std::int64_t>(v, path)));
      case Primitive::kInt64:
        return number(get<std::int64_t>(v, path));
      case Primitive::kFloat32:
        return number(static_cast<float>(get<double>(v, path)));
      case Primitive::kFloat64:
        return number(get<double>(v, path));
      case Primitive::kString: {
        const auto& s = get<std::string>(v, path);
        number(static_cast<std::uint32_t>(s.size() + 1));
        out_.insert(out_.end(), s.begin(), s.end());
        out_.push_back(0);
        return;
      }
    }
  }

  template <typename T>
  const T& get(const Value& v, const std::string& path) {
    const auto* p = std::get_if<T>(&v.data);
    if (!p) fail(path, "a value of the wrong kind");
    return *p;
  }

  // Little endian, as the header says: this is an x86-64 or arm64 host (both little endian).
  template <typename T>
  void number(T x) {
    static_assert(std::endian::native == std::endian::little);
    const std::size_t align = sizeof(T) < 8 ? sizeof(T) : 8;
    while ((out_.size() - kHeader) % align != 0) out_.push_back(0);
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &x, sizeof(T));
    out_.insert(out_.end(), bytes, bytes + sizeof(T));
  }

  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw EncodeError((path.empty() ? std::string("message") : path) + ": " + what);
  }

  std::vector<std::uint8_t> out_;
};

}  // namespace

std::vector<std::uint8_t> encode(const Schema& schema, const Value& value) {
  Writer w;
  w.message(schema, value, "");
  return w.take();
}

}  // namespace duo::message
