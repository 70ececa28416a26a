#include "duo/common/config/section.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace duo::config {

Section::Section(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(file_, path_, "expected a mapping");
  }
}

bool Section::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key];
}

std::string Section::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void Section::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_, key_path(key), what);
}

Section Section::section(const std::string& key) {
  read_.insert(key);
  YAML::Node child = has(key) ? node_[key] : YAML::Node();
  return Section(child, file_, key_path(key));
}

void Section::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!read_.count(key)) fail(key, "unknown key");
  }
}

namespace detail {
void check_finite(double v, const Section& s, const std::string& key) {
  if (!std::isfinite(v)) s.fail(key, "must be a finite number");
}
}  // namespace detail

Section load_section_text(const std::string& yaml, const std::string& display_name) {
  try {
    return Section(YAML::Load(yaml), display_name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(display_name, "", std::string("not valid YAML: ") + e.msg + " (line " +
                                            std::to_string(e.mark.line + 1) + ")");
  }
}

Section load_section_file(const std::filesystem::path& file) {
  if (file.empty()) return Section(YAML::Node(), "<defaults>", "");
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), "", "cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_section_text(ss.str(), file.string());
}

}  // namespace duo::config
