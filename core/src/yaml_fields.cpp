#include "yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "duo/core/scenario.hpp"

namespace duo::core::yaml {
namespace {

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

void render_into(const YAML::Node& node, std::string& out, int depth) {
  if (out.size() > 64) return;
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
      if (out.size() > 64) break;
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
      if (out.size() > 64) break;
    }
    out += "}";
  }
}

// Edit distance, for "did you mean" on a misspelt key.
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

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace

void Field::fail(const std::string& what) const { throw ScenarioError(file, path, what); }

std::string Field::render() const {
  std::string out;
  render_into(node, out, 0);
  if (out.size() > 64) out = out.substr(0, 60) + "...";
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

int Field::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected a whole number, got " + render());
  return static_cast<int>(v);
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
  for (const auto& item : node) {
    double v = 0;
    if (!item.IsScalar()) fail(std::string("expected ") + shape + ", got " + render());
    try {
      v = item.as<double>();
    } catch (const YAML::Exception&) {
      fail(std::string("expected ") + shape + " of numbers, got " + render());
    }
    if (!std::isfinite(v)) fail("must be finite numbers, got " + render());
    out.push_back(v);
  }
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

Mapping::Mapping(const Field& field, std::initializer_list<const char*> allowed) : self_(field) {
  if (!field.node || !field.node.IsMap()) {
    field.fail("expected a mapping of keys, got " + field.render());
  }
  std::set<std::string> seen;
  for (const auto& kv : field.node) {
    if (!kv.first.IsScalar()) field.fail("keys must be names, got " + Field{kv.first, field.file, field.path}.render());
    const std::string key = kv.first.Scalar();
    const std::string key_path = join_path(field.path, one_line(key));
    if (!seen.insert(key).second) throw ScenarioError(field.file, key_path, "duplicate key");
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* a) { return key == a; });
    if (known) continue;
    std::string hint;
    std::size_t best = 3;  // suggest only close names
    for (const char* a : allowed) {
      // A prefix ("plan" for "planner") counts as close as a one-letter slip.
      const std::string name = a;
      const bool prefix = !key.empty() && (name.rfind(key, 0) == 0 || key.rfind(name, 0) == 0);
      const std::size_t d = prefix ? 1 : edit_distance(key, name);
      if (d < best) {
        best = d;
        hint = std::string(" (did you mean '") + a + "'?)";
      }
    }
    throw ScenarioError(field.file, key_path, "unknown key" + hint);
  }
}

bool Mapping::has(const std::string& key) const { return bool(self_.node[key]); }

std::optional<Field> Mapping::optional(const std::string& key) const {
  const YAML::Node child = self_.node[key];
  if (!child) return std::nullopt;
  return Field{child, self_.file, join_path(self_.path, key)};
}

Field Mapping::required(const std::string& key) const {
  auto f = optional(key);
  if (!f) throw ScenarioError(self_.file, join_path(self_.path, key), "is required");
  return *f;
}

Field load(const std::string& text, const std::string& file) {
  try {
    return Field{YAML::Load(text), file, ""};
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file, "",
                        "not valid YAML: " + one_line(e.msg) + " (line " +
                            std::to_string(e.mark.line + 1) + ", column " +
                            std::to_string(e.mark.column + 1) + ")");
  }
}

}  // namespace duo::core::yaml
