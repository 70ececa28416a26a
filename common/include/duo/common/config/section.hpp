#pragma once
// LEGACY, going away: the key-by-key Section reader, until every reader uses the field lists
// of duo/common/config/fields.hpp.

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "duo/common/config/error.hpp"

namespace duo::config {

//! A view of one YAML mapping that remembers which keys were read. Call finish() (or let
//! the owning Document do it) to refuse the keys nobody read.
class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  //! Reads `key` into `value` when present (keeping the default otherwise).
  //! Throws ConfigError naming the key on a wrong type or a non-finite number.
  template <typename T>
  void read(const std::string& key, T& value);
  //! A required key.
  template <typename T>
  T require(const std::string& key);
  //! A nested mapping (an empty one when absent).
  Section section(const std::string& key);
  //! Refuses any key of this mapping that was not read.
  void finish() const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

//! Loads a YAML file; an empty path gives an empty document (all defaults).
//! Throws ConfigError on unreadable or malformed YAML.
Section load_section_file(const std::filesystem::path& file);
Section load_section_text(const std::string& yaml, const std::string& display_name);

// --- implementation of the templates ---------------------------------------------------------

namespace detail {
void check_finite(double v, const Section& s, const std::string& key);
inline void check_value(double v, const Section& s, const std::string& key) {
  check_finite(v, s, key);
}
template <typename T>
void check_value(const T&, const Section&, const std::string&) {}
}  // namespace detail

template <typename T>
void Section::read(const std::string& key, T& value) {
  read_.insert(key);
  if (!node_ || !node_.IsMap() || !node_[key]) return;
  try {
    value = node_[key].as<T>();
  } catch (const YAML::Exception&) {
    fail(key, "has the wrong type");
  }
  detail::check_value(value, *this, key);
}

template <typename T>
T Section::require(const std::string& key) {
  if (!has(key)) fail(key, "is required");
  T value{};
  read(key, value);
  return value;
}

}  // namespace duo::config
