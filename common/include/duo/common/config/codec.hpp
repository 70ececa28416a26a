#pragma once
// How one value type is read from a Field, written for --print-config, and checked against a
// Rule. Numbers, whole numbers (each integer type in its own range), booleans, texts, lists of
// numbers, `auto`-able optionals and enums (through their ADL `enum_table`) are built in; a
// component adds a type by specialising Codec (duo/common/config/eigen.hpp does for vectors).

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "duo/common/config/node.hpp"
#include "duo/common/config/rule.hpp"
#include "duo/common/enum_table.hpp"

namespace duo::config {

template <typename T, typename Enable = void>
struct Codec;

namespace detail {
std::string encode_text(const std::string& text);  // YAML-quoted when it must be
std::string encode_numbers(const double* v, std::size_t n);
std::string check_numbers(const double* v, std::size_t n, const Rule& rule,
                          const std::string& unit);
}  // namespace detail

template <>
struct Codec<double> {
  static double decode(const Field& f) { return f.number(); }
  static std::string encode(double v) { return format_number(v); }
  static std::string check(double v, const Rule& r, const std::string& unit) {
    return r.check(v, unit);
  }
};

template <typename T>
struct Codec<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static T decode(const Field& f) {
    const long long v = f.integer();
    using L = std::numeric_limits<T>;
    if (!std::in_range<T>(v)) {
      f.fail("must be a whole number in [" + std::to_string(L::min()) + ", " +
             std::to_string(L::max()) + "], got " + f.render());
    }
    return static_cast<T>(v);
  }
  static std::string encode(T v) { return std::to_string(v); }
  static std::string check(T v, const Rule& r, const std::string& unit) {
    return r.check(static_cast<double>(v), unit);
  }
};

template <>
struct Codec<bool> {
  static bool decode(const Field& f) { return f.boolean(); }
  static std::string encode(bool v) { return v ? "true" : "false"; }
  static std::string check(bool, const Rule&, const std::string&) { return ""; }
};

template <>
struct Codec<std::string> {
  static std::string decode(const Field& f) { return f.text(); }
  static std::string encode(const std::string& v) { return detail::encode_text(v); }
  static std::string check(const std::string& v, const Rule& r, const std::string&) {
    return r.check(v);
  }
};

template <>
struct Codec<std::vector<double>> {
  static std::vector<double> decode(const Field& f) { return f.numbers(); }
  static std::string encode(const std::vector<double>& v) {
    return detail::encode_numbers(v.data(), v.size());
  }
  static std::string check(const std::vector<double>& v, const Rule& r, const std::string& u) {
    return detail::check_numbers(v.data(), v.size(), r, u);
  }
};

template <std::size_t N>
struct Codec<std::array<double, N>> {
  static std::array<double, N> decode(const Field& f) {
    const auto v = f.numbers(N, ("a list of " + std::to_string(N) + " numbers").c_str());
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  static std::string encode(const std::array<double, N>& v) {
    return detail::encode_numbers(v.data(), N);
  }
  static std::string check(const std::array<double, N>& v, const Rule& r, const std::string& u) {
    return detail::check_numbers(v.data(), N, r, u);
  }
};

//! `auto` (nullopt) or a value: the scenario's `N: auto` and `length: auto`.
template <typename T>
struct Codec<std::optional<T>> {
  static std::optional<T> decode(const Field& f) {
    if (f.is_auto()) return std::nullopt;
    return Codec<T>::decode(f);
  }
  static std::string encode(const std::optional<T>& v) {
    return v ? Codec<T>::encode(*v) : std::string("auto");
  }
  static std::string check(const std::optional<T>& v, const Rule& r, const std::string& u) {
    return v ? Codec<T>::check(*v, r, u) : std::string();
  }
};

// An enum is a config value through its one table of names (duo/common/enum_table.hpp).
using duo::enum_from_name;
using duo::enum_name;
using duo::enum_names;
using duo::NamedEnum;

template <NamedEnum E>
struct Codec<E> {
  static E decode(const Field& f) {
    const std::string name = f.text();
    if (auto v = enum_from_name<E>(name)) return *v;
    f.fail("must be one of " + enum_names<E>() + ", got " + f.render());
  }
  static std::string encode(E v) { return enum_name(v); }
  static std::string check(E, const Rule&, const std::string&) { return ""; }
};

}  // namespace duo::config
