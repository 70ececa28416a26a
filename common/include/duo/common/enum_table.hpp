#pragma once
// One table of names per enum that crosses a boundary (a state on a topic, a code in a reply, a
// value in a config file): to_string, parsing and the config reader all use it, so the writer
// and its readers cannot disagree. An enum E takes part by declaring, beside it,
//
//   constexpr auto enum_table(E) { return std::array{std::pair{E::kA, "a"}, ...}; }
//   static_assert(duo::enum_table_complete(enum_table(E{}), E::kLast));
//
// and ADL finds it.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace duo {

template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_table(e);
};

//! A table lookup loses the -Wswitch warning a switch gives for a new value; this keeps a table
//! honest: one row per value from its first row's up to `last`, in the enum's order.
template <typename E, std::size_t N>
constexpr bool enum_table_complete(const std::array<std::pair<E, const char*>, N>& table, E last) {
  using U = std::underlying_type_t<E>;
  if (N == 0) return false;
  const auto first = static_cast<U>(table[0].first);
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<U>(table[i].first) != first + static_cast<U>(i)) return false;
  }
  return static_cast<U>(last) == first + static_cast<U>(N - 1);
}

//! The name of `value`; `fallback` for a value cast from outside the enum.
template <NamedEnum E>
constexpr const char* enum_name(E value, const char* fallback = "?") {
  for (const auto& [v, name] : enum_table(E{})) {
    if (v == value) return name;
  }
  return fallback;
}

//! The value named `name`; nullopt for any other text (a newer or broken sender).
template <NamedEnum E>
constexpr std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& [v, n] : enum_table(E{})) {
    if (name == n) return v;
  }
  return std::nullopt;
}

//! "odom, joint_states": every name, for messages.
template <NamedEnum E>
std::string enum_names() {
  std::string out;
  for (const auto& entry : enum_table(E{})) {
    out += (out.empty() ? "" : ", ") + std::string(entry.second);
  }
  return out;
}

}  // namespace duo
