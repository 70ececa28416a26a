#include "duo/common/config/node.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "duo/common/input.hpp"

namespace duo::config {
namespace {

constexpr std::size_t kRenderMax = 64;

void render_into(const YAML::Node& node, std::string& out, int depth) {
  if (out.size() > kRenderMax) return;
  if (!node || node.IsNull()) {
    out += "null";
  } else if (node.IsScalar()) {
    out += node.Scalar();
  } else if (depth > 3) {
    out += "...";
  } else if (node.IsSequence()) {
    out += "[";
    bool first = true;
    for (const auto& item : node) {
      if (!first) out += ", ";
      first = false;
      render_into(item, out, depth + 1);
      if (out.size() > kRenderMax) break;
    }
    out += "]";
  } else if (node.IsMap()) {
    out += "{";
    bool first = true;
    for (const auto& kv : node) {
      if (!first) out += ", ";
      first = false;
      render_into(kv.first, out, depth + 1);
      out += ": ";
      render_into(kv.second, out, depth + 1);
      if (out.size() > kRenderMax) break;
    }
    out += "}";
  }
}

// One number of a list, or the refusal naming the list's shape.
double list_number(const Field& list, const YAML::Node& item, const std::string& shape) {
  double v = 0;
  if (!item.IsScalar()) list.fail("expected " + shape + ", got " + list.render());
  try {
    v = item.as<double>();
  } catch (const YAML::Exception&) {
    list.fail("expected " + shape + " of numbers, got " + list.render());
  }
  if (!std::isfinite(v)) list.fail("must be finite numbers, got " + list.render());
  return v;
}

}  // namespace

void Field::fail(const std::string& what) const { throw ConfigError(file, path, what); }

std::string Field::render() const {
  std::string out;
  render_into(node, out, 0);
  if (out.size() > kRenderMax) out = out.substr(0, 60) + "...";
  return one_line(out);
}

double Field::number() const {
  if (!node || !node.IsScalar()) fail("expected a number, got " + render());
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got " + render());
  }
  if (!std::isfinite(v)) fail("must be a finite number, got " + render());
  return v;
}

long long Field::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e15) fail("expected a whole number, got " + render());
  return static_cast<long long>(v);
}

bool Field::boolean() const {
  if (node && node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("expected true or false, got " + render());
}

std::string Field::text() const {
  if (!node || !node.IsScalar()) fail("expected a text value, got " + render());
  return node.Scalar();
}

bool Field::is_auto() const { return node && node.IsScalar() && node.Scalar() == "auto"; }

std::vector<double> Field::numbers(std::size_t count, const char* shape) const {
  if (!node || !node.IsSequence() || node.size() != count) {
    fail(std::string("expected ") + shape + ", got " + render());
  }
  std::vector<double> out;
  out.reserve(count);
  for (const auto& item : node) out.push_back(list_number(*this, item, shape));
  return out;
}

std::vector<double> Field::numbers() const {
  if (!node || !node.IsSequence()) fail("expected a list of numbers, got " + render());
  std::vector<double> out;
  out.reserve(node.size());
  for (const auto& item : node) out.push_back(list_number(*this, item, "a list"));
  return out;
}

std::vector<Field> Field::items() const {
  if (!node || !node.IsSequence()) fail("expected a list, got " + render());
  std::vector<Field> out;
  std::size_t i = 0;
  for (const auto& item : node) {
    out.push_back({item, file, path + "[" + std::to_string(i++) + "]"});
  }
  return out;
}

Field Field::child(const std::string& key) const {
  YAML::Node c = (node && node.IsMap()) ? node[key] : YAML::Node(YAML::NodeType::Undefined);
  return Field{c, file, join_path(path, key)};
}

Mapping::Mapping(const Field& field, std::initializer_list<const char*> allowed,
                 bool absent_is_empty)
    : Mapping(field, std::vector<std::string>(allowed.begin(), allowed.end()), absent_is_empty) {}

Mapping::Mapping(const Field& field, const std::vector<std::string>& allowed, bool absent_is_empty)
    : self_(field) {
  if (absent_is_empty && field.absent()) return;
  if (!field.node || !field.node.IsMap()) {
    field.fail("expected a mapping of keys, got " + field.render());
  }
  std::set<std::string> seen;
  for (const auto& kv : field.node) {
    if (!kv.first.IsScalar()) {
      field.fail("keys must be names, got " + Field{kv.first, field.file, field.path}.render());
    }
    const std::string key = kv.first.Scalar();
    const std::string key_path = join_path(field.path, key);
    if (!seen.insert(key).second) throw ConfigError(field.file, key_path, "duplicate key");
    bool known = false;
    for (const auto& a : allowed) known = known || key == a;
    if (!known) throw ConfigError(field.file, key_path, "unknown key" + near_miss(key, allowed));
  }
}

bool Mapping::has(const std::string& key) const {
  return self_.node && self_.node.IsMap() && bool(self_.node[key]);
}

std::optional<Field> Mapping::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return self_.child(key);
}

Field Mapping::required(const std::string& key) const {
  auto f = optional(key);
  if (!f) throw ConfigError(self_.file, join_path(self_.path, key), "is required");
  return *f;
}

Field load_text(const std::string& text, const std::string& file) {
  try {
    return Field{YAML::Load(text), file, ""};
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "",
                      "not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) +
                          ", column " + std::to_string(e.mark.column + 1) + ")");
  }
}

Field load_file(const std::filesystem::path& file, std::size_t max_bytes) {
  if (file.empty()) return Field{YAML::Node(YAML::NodeType::Undefined), "<defaults>", ""};
  if (const std::string why = input::file_problem(file); !why.empty()) {
    throw ConfigError(file.string(), "", why);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), "", "cannot be read");
  std::string text;
  text.resize(max_bytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_bytes) {
    throw ConfigError(file.string(), "",
                      "is larger than " + std::to_string(max_bytes / 1024) + " KiB");
  }
  return load_text(text, file.string());
}

}  // namespace duo::config
