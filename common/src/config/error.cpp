#include "duo/common/config/error.hpp"

#include <algorithm>
#include <vector>

namespace duo::config {

ConfigError::ConfigError(const std::string& file, const std::string& key_path,
                         const std::string& what)
    : std::runtime_error(one_line("error: " + (file.empty() ? "" : file + ": ") +
                                  (key_path.empty() ? "" : key_path + ": ") + what)),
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
