#include "unit_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace duo::test {
namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

UnitFile::UnitFile(const std::filesystem::path& path) : name_(path.filename().string()) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  std::string line, section;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto where = [&] { return path.string() + ":" + std::to_string(number) + ": "; };
    line = trim(line);
    // A continued value: the next lines belong to it up to one not ending in a backslash.
    while (!line.empty() && line.back() == '\\') {
      std::string next;
      if (!std::getline(in, next)) throw std::runtime_error(where() + "continues past the end");
      ++number;
      line = trim(line.substr(0, line.size() - 1)) + " " + trim(next);
    }
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      if (line.back() != ']') throw std::runtime_error(where() + "unclosed section header");
      section = line.substr(1, line.size() - 2);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos || section.empty()) {
      throw std::runtime_error(where() + "not Key=Value in a section: " + line);
    }
    entries_.push_back({section, trim(line.substr(0, eq)), trim(line.substr(eq + 1))});
  }
}

std::string UnitFile::type() const { return name_.substr(name_.rfind('.') + 1); }

bool UnitFile::is_template() const { return name_.find("@.") != std::string::npos; }

std::string UnitFile::instance_name(const std::string& instance) const {
  if (!is_template()) return name_;
  const auto at = name_.find("@.");
  return name_.substr(0, at + 1) + instance + name_.substr(at + 1);
}

std::vector<std::string> UnitFile::values(const std::string& section,
                                          const std::string& key) const {
  std::vector<std::string> out;
  for (const auto& e : entries_) {
    if (e.section == section && e.key == key) out.push_back(e.value);
  }
  return out;
}

std::vector<std::string> UnitFile::words(const std::string& section, const std::string& key) const {
  std::vector<std::string> out;
  for (const auto& v : values(section, key)) {
    std::istringstream in(v);
    for (std::string w; in >> w;) out.push_back(w);
  }
  return out;
}

std::string UnitFile::last(const std::string& section, const std::string& key) const {
  const auto all = values(section, key);
  return all.empty() ? "" : all.back();
}

bool UnitFile::has(const std::string& section, const std::string& key) const {
  return !values(section, key).empty();
}

}  // namespace duo::test
