#include "duo/message/cdr_reader.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <vector>

namespace duo::message {
namespace {

// The encapsulation identifiers of the header's first two bytes (DDS-XTypes 7.6.3.1.2).
constexpr std::uint16_t kCdrBe = 0x0000;
constexpr std::uint16_t kCdrLe = 0x0001;
constexpr std::size_t kHeaderSize = 4;

std::string encapsulation_name(std::uint16_t id) {
  switch (id) {
    case 0x0002:
      return "PL_CDR_BE";
    case 0x0003:
      return "PL_CDR_LE";
    case 0x0006:
      return "CDR2_BE";
    case 0x0007:
      return "CDR2_LE";
    case 0x0008:
      return "D_CDR2_BE";
    case 0x0009:
      return "D_CDR2_LE";
    case 0x000a:
      return "PL_CDR2_BE";
    case 0x000b:
      return "PL_CDR2_LE";
    default:
      return fmt::format("0x{:04x}", id);
  }
}

class Reader {
 public:
  Reader(std::span<const std::uint8_t> body, bool little_endian)
      : body_(body), swap_(little_endian != (std::endian::native == std::endian::little)) {}

  Value message(const Schema& schema) {
    Fields fields;
    fields.reserve(schema.fields.size());
    for (const auto& f : schema.fields) {
      path_.push_back(f.name);
      fields.emplace_back(f.name, field(f));
      path_.pop_back();
    }
    return {std::move(fields)};
  }

  std::size_t offset() const { return offset_; }

 private:
  Value field(const Field& f) {
    switch (f.shape) {
      case Field::Shape::kSingle:
        return element(f);
      case Field::Shape::kArray:
        return elements(f, f.size);
      case Field::Shape::kSequence: {
        const std::uint64_t count = number<std::uint32_t>();
        if (f.size > 0 && count > f.size) {
          fail(fmt::format("a sequence of {} elements, over its bound of {}", count, f.size));
        }
        // Each element takes at least one byte: a count past the bytes left is a lie, refused
        // before anything is allocated for it.
        if (count > remaining()) {
          fail(fmt::format("a sequence of {} elements in the {} bytes left", count, remaining()));
        }
        return elements(f, static_cast<std::size_t>(count));
      }
    }
    return {};
  }

  Value elements(const Field& f, std::size_t count) {
    List list;
    list.reserve(count);
    // By index, not by reference: a nested element pushes onto path_, which may reallocate.
    const std::size_t at = path_.size() - 1;
    const std::size_t base = path_[at].size();
    for (std::size_t i = 0; i < count; ++i) {
      path_[at].resize(base);
      path_[at] += fmt::format("[{}]", i);
      list.push_back(element(f));
    }
    path_[at].resize(base);
    return {std::move(list)};
  }

  Value element(const Field& f) {
    if (f.nested) return message(*f.nested);
    switch (*f.primitive) {
      case Primitive::kBool: {
        const auto b = number<std::uint8_t>();
        if (b > 1) fail(fmt::format("a bool of {}, neither 0 nor 1", b));
        return {b == 1};
      }
      case Primitive::kByte:
      case Primitive::kChar:
      case Primitive::kUint8:
        return {std::uint64_t{number<std::uint8_t>()}};
      case Primitive::kInt8:
        return {std::int64_t{number<std::int8_t>()}};
      case Primitive::kInt16:
        return {std::int64_t{number<std::int16_t>()}};
      case Primitive::kUint16:
        return {std::uint64_t{number<std::uint16_t>()}};
      case Primitive::kInt32:
        return {std::int64_t{number<std::int32_t>()}};
      case Primitive::kUint32:
        return {std::uint64_t{number<std::uint32_t>()}};
      case Primitive::kInt64:
        return {number<std::int64_t>()};
      case Primitive::kUint64:
        return {number<std::uint64_t>()};
      case Primitive::kFloat32:
        return {static_cast<double>(number<float>())};
      case Primitive::kFloat64:
        return {number<double>()};
      case Primitive::kString:
        return {string()};
    }
    return {};
  }

  std::string string() {
    const std::uint32_t length = number<std::uint32_t>();  // with its NUL
    if (length > remaining()) {
      fail(fmt::format("a string of {} bytes in the {} bytes left", length, remaining()));
    }
    if (length == 0) return {};  // no NUL at all: Fast CDR reads it as empty, so do we
    const auto* begin = body_.data() + offset_;
    if (begin[length - 1] != 0) fail(fmt::format("a string of {} bytes without its NUL", length));
    offset_ += length;
    return {reinterpret_cast<const char*>(begin), length - 1};
  }

  template <typename T>
  T number() {
    // Aligned to its size, from the start of the body (XCDR1: 8 at most).
    const std::size_t align = sizeof(T);
    const std::size_t padded = (offset_ + align - 1) / align * align;
    if (padded > body_.size() || body_.size() - padded < sizeof(T)) {
      fail(fmt::format("the sample ends at byte {} of the body, before this {}-byte value",
                       body_.size(), sizeof(T)));
    }
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, body_.data() + padded, sizeof(T));
    if (swap_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    offset_ = padded + sizeof(T);
    return value;
  }

  std::size_t remaining() const { return body_.size() - offset_; }

  [[noreturn]] void fail(const std::string& what) const {
    std::string path;
    for (const auto& p : path_) path += (path.empty() ? "" : ".") + p;
    throw DecodeError(fmt::format("{}: {}", path.empty() ? "(message)" : path, what));
  }

  std::span<const std::uint8_t> body_;
  bool swap_;
  std::size_t offset_{0};
  std::vector<std::string> path_;
};

}  // namespace

Value decode(const Schema& schema, std::span<const std::uint8_t> cdr, std::size_t* used) {
  if (cdr.size() < kHeaderSize) {
    throw DecodeError(
        fmt::format("a sample of {} bytes, shorter than its 4-byte header", cdr.size()));
  }
  const auto id = static_cast<std::uint16_t>((cdr[0] << 8) | cdr[1]);
  if (id != kCdrBe && id != kCdrLe) {
    throw DecodeError(
        fmt::format("encapsulation {}, not plain CDR (CDR_BE or CDR_LE)", encapsulation_name(id)));
  }
  Reader reader(cdr.subspan(kHeaderSize), id == kCdrLe);
  Value value = reader.message(schema);
  const std::size_t left = cdr.size() - kHeaderSize - reader.offset();
  if (left > 3) {
    throw DecodeError(
        fmt::format("{} bytes left after the last field: not a {}?", left, schema.ros_name));
  }
  if (used) *used = kHeaderSize + reader.offset();
  return value;
}

}  // namespace duo::message
