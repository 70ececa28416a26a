#include <yaml-cpp/yaml.h>

#include "duo/common/config/codec.hpp"
#include "duo/common/config/fields.hpp"

namespace duo::config {

namespace detail {

std::string encode_text(const std::string& text) {
  YAML::Emitter e;
  e << text;
  return e.c_str();
}

std::string encode_numbers(const double* v, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? ", " : "") + format_number(v[i]);
  return out + "]";
}

std::string check_numbers(const double* v, std::size_t n, const Rule& rule,
                          const std::string& unit) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::string why = rule.check(v[i], unit);
    if (!why.empty()) return "item " + std::to_string(i) + " " + why;
  }
  return "";
}

}  // namespace detail

std::string Printer::comment(const std::string& help, const std::string& unit,
                             const std::string& rule, const std::string& differing_default) {
  std::string out = help;
  if (!unit.empty()) out += (out.empty() ? "[" : " [") + unit + "]";
  std::string extra = rule;
  if (!differing_default.empty()) {
    extra += (extra.empty() ? "default " : "; default ") + differing_default;
  }
  if (!extra.empty()) out += (out.empty() ? "(" : " (") + extra + ")";
  return out;
}

void Printer::line(const char* name, const std::string& value, const std::string& comment) {
  out_ << std::string(indent_, ' ') << name << ": " << value;
  if (!comment.empty()) out_ << "  # " << comment;
  out_ << "\n";
}

}  // namespace duo::config
