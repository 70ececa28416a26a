#include "duo/common/machine_environment.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "duo/common/input.hpp"

namespace duo::app {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

bool valid_key(const std::string& key) {
  if (key.empty() || std::isdigit(static_cast<unsigned char>(key[0]))) return false;
  for (char c : key) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// The value after '=': quoted wholly, or bare. Empty optional: an unterminated quote or text
// after the closing quote.
std::optional<std::string> unquote(const std::string& raw) {
  const std::string v = trim(raw);
  if (v.empty() || (v[0] != '"' && v[0] != '\'')) return v;
  const char quote = v[0];
  std::string out;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const char c = v[i];
    if (c == quote) {
      if (i + 1 != v.size()) return std::nullopt;
      return out;
    }
    if (quote == '"' && c == '\\' && i + 1 < v.size()) {
      out += v[++i];
      continue;
    }
    out += c;
  }
  return std::nullopt;
}

}  // namespace

std::map<std::string, std::string> parse_environment_file(const std::string& text,
                                                          const std::string& name) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    const auto eq = t.find('=');
    const std::string key = eq == std::string::npos ? "" : trim(t.substr(0, eq));
    const auto value = eq == std::string::npos ? std::nullopt : unquote(t.substr(eq + 1));
    if (!valid_key(key) || !value) {
      throw std::invalid_argument(name + ":" + std::to_string(number) +
                                  ": expected KEY=VALUE (systemd EnvironmentFile), got '" +
                                  input::printable(t, 60) + "'");
    }
    out[key] = *value;  // as systemd: the last assignment of a key wins
  }
  return out;
}

std::string machine_environment_path() {
  const char* v = std::getenv(kMachineEnvironmentVariable);
  return v != nullptr && *v != '\0' ? v : kMachineEnvironmentFile;
}

std::optional<std::string> machine_setting(const std::string& key) {
  const std::string path = machine_environment_path();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;  // as EnvironmentFile=-
  if (const auto problem = input::file_problem(path); !problem.empty()) {
    throw std::invalid_argument("machine environment " + input::path_message(path, problem));
  }
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  const auto settings = parse_environment_file(text.str(), path);
  const auto it = settings.find(key);
  if (it == settings.end()) return std::nullopt;
  return it->second;
}

}  // namespace duo::app
