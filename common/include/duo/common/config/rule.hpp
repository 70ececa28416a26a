#pragma once
// What a config value must satisfy, stated once beside the field: a number's range, a text's
// choices. Each rule words its own refusal ("must be in [10, 2000] Hz, got 5") and its own
// summary for --print-config ("in [10, 2000]").

#include <optional>
#include <string>
#include <vector>

namespace duo::config {

class Rule {
 public:
  //! Anything of the field's type (numbers still must be finite).
  Rule() = default;
  static Rule positive() { return above(0); }         // > 0
  static Rule non_negative() { return at_least(0); }  // >= 0
  static Rule above(double lo);                       // > lo
  static Rule at_least(double lo);                    // >= lo
  static Rule at_most(double hi);                     // <= hi
  static Rule in(double lo, double hi);               // [lo, hi]
  static Rule above_up_to(double lo, double hi);      // (lo, hi]
  //! A text that is one of `choices` (for enums the choices come from the enum itself).
  static Rule one_of(std::vector<std::string> choices);
  //! A text that is not empty.
  static Rule non_empty();

  //! "" when `v` satisfies the rule, else the refusal ("must be > 0 s, got -1").
  std::string check(double v, const std::string& unit) const;
  std::string check(const std::string& v) const;
  //! The rule in a few words ("> 0", "in [10, 2000]", "one of mrac, model"); "" for none.
  std::string summary() const;
  bool constrains_numbers() const { return lo_ || hi_; }

 private:
  std::optional<double> lo_, hi_;
  bool lo_open_{false};
  std::vector<std::string> choices_;
  bool non_empty_{false};
};

//! Numbers as a person writes them: the shortest text that reads back the same (0.1, 1e-07).
std::string format_number(double v);

}  // namespace duo::config
