#pragma once
// The one refusal of every configuration and task reader: one line naming the file, the key
// path and what is wrong, as ../shared/spec/scenario.md words it for scenarios:
//   error: duo-bridge.yaml: bridge.cycle_rate: must be in [10, 2000] Hz, got 5

#include <stdexcept>
#include <string>

namespace duo::config {

class ConfigError : public std::runtime_error {
 public:
  //! `file` names the source ("lab-8.yaml", "request"); an empty one or an empty `key_path`
  //! is left out of the line. Newlines in any part become spaces: the refusal stays one line;
  //! other control characters and bad UTF-8 are escaped (duo::input::printable).
  ConfigError(const std::string& file, const std::string& key_path, const std::string& what);
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }

 private:
  std::string file_;
  std::string key_path_;
};

//! "a" + "b" -> "a.b"; "" + "b" -> "b".
std::string join_path(const std::string& base, const std::string& key);
//! The text with its line breaks turned into spaces.
std::string one_line(std::string text);
//! " (did you mean 'mass'?)" when one of `known` is close to `key` (a slip of a letter or two,
//! or a prefix), else "".
template <typename Names>
std::string near_miss(const std::string& key, const Names& known);
std::size_t edit_distance(const std::string& a, const std::string& b);

template <typename Names>
std::string near_miss(const std::string& key, const Names& known) {
  std::string hint;
  std::size_t best = 3;  // suggest only close names
  for (const auto& candidate : known) {
    const std::string name(candidate);
    // A prefix ("plan" for "planner") counts as close as a one-letter slip.
    const bool prefix = !key.empty() && (name.rfind(key, 0) == 0 || key.rfind(name, 0) == 0);
    const std::size_t d = prefix ? 1 : edit_distance(key, name);
    if (d < best) {
      best = d;
      hint = " (did you mean '" + name + "'?)";
    }
  }
  return hint;
}

}  // namespace duo::config
