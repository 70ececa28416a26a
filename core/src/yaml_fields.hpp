#pragma once
// Strict reading of a YAML document for the scenario reader: every value is read through a
// Field that knows its key path, so each refusal names the file, the key and the fault.
// Internal to tetherduo::core.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace duo::core::yaml {

//! Where a value sits: the file's display name and the key path ("objects[3].position").
struct Field {
  YAML::Node node;
  std::string file;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const;  // throws ScenarioError
  //! The value as written, compact and at most ~60 characters, for messages.
  std::string render() const;

  double number() const;                      // a finite number
  int integer() const;                        // a whole number
  std::string text() const;                   // a scalar string
  bool is_auto() const;                       // the scalar "auto"
  //! A sequence of exactly `count` finite numbers; `shape` names it ("[x, y]").
  std::vector<double> numbers(std::size_t count, const char* shape) const;
  //! A sequence (possibly empty); items are named path[i].
  std::vector<Field> items() const;
};

//! A mapping whose keys are checked against the allowed ones when it is opened: unknown keys
//! (with a suggestion when one is close), duplicates and non-string keys are refused.
class Mapping {
 public:
  Mapping(const Field& field, std::initializer_list<const char*> allowed);

  bool has(const std::string& key) const;
  std::optional<Field> optional(const std::string& key) const;
  Field required(const std::string& key) const;
  const Field& self() const { return self_; }

 private:
  Field self_;
};

//! Parses YAML text into the root Field (path ""), refusing what is not valid YAML.
Field load(const std::string& text, const std::string& file);

}  // namespace duo::core::yaml
