#pragma once
// Scalars as ros2 topic echo prints them: it is Python, so numbers are Python's repr and its
// YAML is PyYAML's (yaml.dump with allow_unicode). DDS-free.

#include <string>
#include <string_view>

namespace duo::message {

//! Python's repr(float) (and str()): the shortest text that reads back to `x`, "1.0", "0.1",
//! "1e-09", "1e+16", "nan", "inf", "-0.0".
std::string python_float(double x);
//! PyYAML's float: the repr lowercased, ".0" added to an exponent without a point ("1.0e-09"),
//! ".nan", ".inf", "-.inf".
std::string yaml_float(double x);
//! A string as PyYAML writes it as a block value: plain when it reads back as the same string,
//! else 'single quoted' ('' for empty, "true", "1.5", "a: b"), else "double quoted" with escapes
//! (control characters). `indent` is the column a single-quoted line break continues at (the
//! key's column + 2 for a mapping value, as PyYAML).
std::string yaml_string(std::string_view s, int indent = 0);
//! Python's repr(str), as in a printed list: 'text', or "it's" when it holds ' and no ".
std::string python_repr(std::string_view s);
//! The number of characters (UTF-8 code points) of `s`, as Python's len(); a byte that is not
//! UTF-8 counts as one.
std::size_t python_length(std::string_view s);
//! The first `n` characters of `s` (UTF-8 code points).
std::string_view python_prefix(std::string_view s, std::size_t n);

}  // namespace duo::message
