#include "duo/common/config/rule.hpp"

#include <charconv>
#include <cmath>

namespace duo::config {

Rule Rule::above(double lo) {
  Rule r;
  r.lo_ = lo;
  r.lo_open_ = true;
  return r;
}

Rule Rule::at_least(double lo) {
  Rule r;
  r.lo_ = lo;
  return r;
}

Rule Rule::at_most(double hi) {
  Rule r;
  r.hi_ = hi;
  return r;
}

Rule Rule::in(double lo, double hi) {
  Rule r;
  r.lo_ = lo;
  r.hi_ = hi;
  return r;
}

Rule Rule::above_up_to(double lo, double hi) {
  Rule r = in(lo, hi);
  r.lo_open_ = true;
  return r;
}

Rule Rule::one_of(std::vector<std::string> choices) {
  Rule r;
  r.choices_ = std::move(choices);
  return r;
}

Rule Rule::non_empty() {
  Rule r;
  r.non_empty_ = true;
  return r;
}

std::string Rule::summary() const {
  if (lo_ && hi_) {
    return std::string("in ") + (lo_open_ ? "(" : "[") + format_number(*lo_) + ", " +
           format_number(*hi_) + "]";
  }
  if (lo_) return (lo_open_ ? "> " : ">= ") + format_number(*lo_);
  if (hi_) return "<= " + format_number(*hi_);
  if (!choices_.empty()) {
    std::string out = "one of ";
    for (std::size_t i = 0; i < choices_.size(); ++i) out += (i ? ", " : "") + choices_[i];
    return out;
  }
  if (non_empty_) return "not empty";
  return "";
}

std::string Rule::check(double v, const std::string& unit) const {
  if (!std::isfinite(v)) return "must be a finite number, got " + format_number(v);
  const bool low = lo_ && (lo_open_ ? !(v > *lo_) : !(v >= *lo_));
  const bool high = hi_ && !(v <= *hi_);
  if (!low && !high) return "";
  return "must be " + summary() + (unit.empty() ? "" : " " + unit) + ", got " + format_number(v);
}

std::string Rule::check(const std::string& v) const {
  if (non_empty_ && v.empty()) return "must not be empty";
  if (choices_.empty()) return "";
  for (const auto& c : choices_) {
    if (c == v) return "";
  }
  return "must be " + summary() + ", got '" + v + "'";
}

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace duo::config
