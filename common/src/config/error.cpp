#include "duo/common/config/error.hpp"

#include <algorithm>
#include <vector>

#include "duo/common/input.hpp"

namespace duo::config {
namespace {
constexpr std::size_t kMaxLine = 400;  // characters of one refusal
}  // namespace

ConfigError::ConfigError(const std::string& file, const std::string& key_path,
                         const std::string& what)
    // The parts may hold raw bytes of the input (a key, a value, a file name): escaped.
    : std::runtime_error(
          input::printable(one_line("error: " + (file.empty() ? "" : file + ": ") +
                                    (key_path.empty() ? "" : key_path + ": ") + what),
                           kMaxLine)),
      file_(file),
      key_path_(key_path) {}

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace duo::config
