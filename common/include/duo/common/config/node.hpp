#pragma once
// The strict YAML reader under every config and the scenario: a Field knows where its value
// sits (file and key path), so every refusal names them; a Mapping refuses unknown keys (with
// a near-miss suggestion), duplicate keys and keys that are not names.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "duo/common/config/error.hpp"

namespace duo::config {

//! One value of a document and where it sits: the file's display name and the key path
//! ("objects[3].position"). A Field may be absent (an undefined node): absent() is then true.
struct Field {
  YAML::Node node;
  std::string file;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const;  // throws ConfigError
  bool absent() const { return !node || node.IsNull(); }
  //! The value as written, compact and at most ~60 characters, for messages.
  std::string render() const;

  double number() const;      // a finite number
  long long integer() const;  // a whole number of at most 1e15 in magnitude
  bool boolean() const;       // true | false
  std::string text() const;   // a scalar string
  bool is_auto() const;       // the scalar "auto"
  //! A sequence of exactly `count` finite numbers; `shape` names it ("[x, y]").
  std::vector<double> numbers(std::size_t count, const char* shape) const;
  //! A sequence of finite numbers of any length.
  std::vector<double> numbers() const;
  //! A sequence (possibly empty); items are named path[i].
  std::vector<Field> items() const;
  //! The child at `key` (absent when not there), named path.key.
  Field child(const std::string& key) const;
};

//! A mapping whose keys are checked against the allowed ones when it is opened: unknown keys
//! (with a suggestion when one is close), duplicates and non-string keys are refused. An
//! absent field opens as an empty mapping when `absent_is_empty`.
class Mapping {
 public:
  Mapping(const Field& field, const std::vector<std::string>& allowed,
          bool absent_is_empty = false);
  Mapping(const Field& field, std::initializer_list<const char*> allowed,
          bool absent_is_empty = false);

  bool has(const std::string& key) const;
  std::optional<Field> optional(const std::string& key) const;
  Field required(const std::string& key) const;
  const Field& self() const { return self_; }

 private:
  Field self_;
};

//! Parses YAML text into the root Field (path ""), refusing what is not valid YAML.
Field load_text(const std::string& text, const std::string& file);
//! Reads and parses a file (at most `max_bytes`); an unreadable file is "<file>: no such file"
//! or "<file>: cannot be read". An empty path gives an absent root named "<defaults>".
Field load_file(const std::filesystem::path& file, std::size_t max_bytes = 4u << 20);

}  // namespace duo::config
