#include "duo/message/scalar_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <regex>
#include <vector>

namespace duo::message {
namespace {

// One character of a UTF-8 string: its code point, or for a byte that does not start a valid
// sequence that byte alone, marked `invalid`.
struct Char {
  char32_t code;
  std::size_t bytes;
  bool invalid;
};

Char next_char(std::string_view s, std::size_t at) {
  const auto b0 = static_cast<unsigned char>(s[at]);
  if (b0 < 0x80) return {b0, 1, false};
  std::size_t n = 0;
  char32_t code = 0;
  if ((b0 & 0xE0) == 0xC0) {
    n = 2;
    code = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    n = 3;
    code = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    n = 4;
    code = b0 & 0x07;
  } else {
    return {b0, 1, true};
  }
  if (at + n > s.size()) return {b0, 1, true};
  for (std::size_t i = 1; i < n; ++i) {
    const auto b = static_cast<unsigned char>(s[at + i]);
    if ((b & 0xC0) != 0x80) return {b0, 1, true};
    code = (code << 6) | (b & 0x3F);
  }
  constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kMin[n] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
    return {b0, 1, true};
  }
  return {code, n, false};
}

std::vector<Char> chars_of(std::string_view s) {
  std::vector<Char> out;
  for (std::size_t at = 0; at < s.size();) {
    out.push_back(next_char(s, at));
    at += out.back().bytes;
  }
  return out;
}

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

bool is_break(char32_t c) { return c == '\n' || c == 0x85 || c == 0x2028 || c == 0x2029; }
bool is_space_or_end(char32_t c) {
  return c == 0 || c == ' ' || c == '\t' || c == '\r' || is_break(c);
}

// PyYAML's printable set with allow_unicode (Emitter.analyze_scalar).
bool printable(const Char& ch) {
  const char32_t c = ch.code;
  if (ch.invalid) return false;
  if (c == '\n' || (c >= 0x20 && c <= 0x7E)) return true;
  return (c == 0x85 || (c >= 0xA0 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
          (c >= 0x10000 && c < 0x10FFFF)) &&
         c != 0xFEFF;
}

// PyYAML's implicit resolvers (YAML 1.1): a plain scalar matching one reads back as a bool,
// int, float, null, timestamp, merge, value or yaml tag, not as a string.
bool resolves_to_non_string(const std::string& s) {
  static const std::regex kImplicit(
      "yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF"
      "|[-+]?(?:[0-9][0-9_]*)\\.[0-9_]*(?:[eE][-+][0-9]+)?|\\.[0-9][0-9_]*(?:[eE][-+][0-9]+)?"
      "|[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\\.[0-9_]*|[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN)"
      "|[-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(?:0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+"
      "|[-+]?[1-9][0-9_]*(?::[0-5]?[0-9])+"
      "|<<|~|null|Null|NULL|"
      "|[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]"
      "|[0-9][0-9][0-9][0-9]-[0-9][0-9]?-[0-9][0-9]?(?:[Tt]|[ \\t]+)[0-9][0-9]?:[0-9][0-9]:"
      "[0-9][0-9](?:\\.[0-9]*)?(?:[ \\t]*(?:Z|[-+][0-9][0-9]?(?::[0-9][0-9])?))?"
      "|=|!|&|\\*");
  return std::regex_match(s, kImplicit);
}

struct Analysis {
  bool allow_plain{true};
  bool allow_single_quoted{true};
};

// Emitter.analyze_scalar, for a block context (not a flow collection, not a simple key).
Analysis analyze(const std::vector<Char>& text, std::string_view s) {
  bool block_indicators = s.starts_with("---") || s.starts_with("...");
  bool line_breaks = false, special = false;
  bool leading_space = false, leading_break = false, trailing_space = false, trailing_break = false,
       break_space = false, space_break = false;
  bool preceded_by_whitespace = true;
  bool followed_by_whitespace = text.size() == 1 || is_space_or_end(text[1].code);
  bool previous_space = false, previous_break = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t ch = text[i].code;
    if (i == 0) {
      if (std::u32string_view(U"#,[]{}&*!|>'\"%@`").find(ch) != std::u32string_view::npos) {
        block_indicators = true;
      }
      if ((ch == '?' || ch == ':' || ch == '-') && followed_by_whitespace) block_indicators = true;
    } else {
      if (ch == ':' && followed_by_whitespace) block_indicators = true;
      if (ch == '#' && preceded_by_whitespace) block_indicators = true;
    }
    if (is_break(ch)) line_breaks = true;
    if (!printable(text[i])) special = true;
    if (ch == ' ') {
      if (i == 0) leading_space = true;
      if (i == text.size() - 1) trailing_space = true;
      if (previous_break) break_space = true;
      previous_space = true;
      previous_break = false;
    } else if (is_break(ch)) {
      if (i == 0) leading_break = true;
      if (i == text.size() - 1) trailing_break = true;
      if (previous_space) space_break = true;
      previous_space = false;
      previous_break = true;
    } else {
      previous_space = previous_break = false;
    }
    preceded_by_whitespace = is_space_or_end(ch);
    followed_by_whitespace = i + 2 >= text.size() || is_space_or_end(text[i + 2].code);
  }
  Analysis a;
  if (leading_space || leading_break || trailing_space || trailing_break) a.allow_plain = false;
  if (break_space) a.allow_plain = a.allow_single_quoted = false;
  if (space_break || special) a.allow_plain = a.allow_single_quoted = false;
  if (line_breaks || block_indicators) a.allow_plain = false;
  return a;
}

// Emitter.write_single_quoted, without line folding (ros2 dumps with width=sys.maxsize).
std::string single_quoted(const std::vector<Char>& text, std::string_view s, int indent) {
  std::string out = "'";
  std::size_t at = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::string_view bytes = s.substr(at, text[i].bytes);
    at += text[i].bytes;
    if (text[i].code == '\'') {
      out += "''";
    } else if (is_break(text[i].code)) {
      // A run of breaks: one more '\n' when it starts with one, then the indent.
      const bool first_in_run = i == 0 || !is_break(text[i - 1].code);
      if (first_in_run && text[i].code == '\n') out += '\n';
      out += bytes;
      if (i + 1 == text.size() || !is_break(text[i + 1].code)) out += std::string(indent, ' ');
    } else {
      out += bytes;
    }
  }
  return out + "'";
}

// Emitter.write_double_quoted's escapes.
std::string double_quoted(const std::vector<Char>& text, std::string_view s) {
  std::string out = "\"";
  std::size_t at = 0;
  for (const auto& ch : text) {
    const std::string_view bytes = s.substr(at, ch.bytes);
    at += ch.bytes;
    const char32_t c = ch.code;
    const bool plain_char =
        !ch.invalid && c != '"' && c != '\\' && c != 0x85 && c != 0x2028 && c != 0x2029 &&
        c != 0xFEFF &&
        ((c >= 0x20 && c <= 0x7E) || (c >= 0xA0 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD));
    if (plain_char) {
      out += bytes;
      continue;
    }
    switch (c) {
      case 0:
        out += "\\0";
        continue;
      case 0x07:
        out += "\\a";
        continue;
      case 0x08:
        out += "\\b";
        continue;
      case 0x09:
        out += "\\t";
        continue;
      case 0x0A:
        out += "\\n";
        continue;
      case 0x0B:
        out += "\\v";
        continue;
      case 0x0C:
        out += "\\f";
        continue;
      case 0x0D:
        out += "\\r";
        continue;
      case 0x1B:
        out += "\\e";
        continue;
      case '"':
        out += "\\\"";
        continue;
      case '\\':
        out += "\\\\";
        continue;
      case 0x85:
        out += "\\N";
        continue;
      case 0xA0:
        out += "\\_";
        continue;
      case 0x2028:
        out += "\\L";
        continue;
      case 0x2029:
        out += "\\P";
        continue;
      default:
        break;
    }
    if (c <= 0xFF) {
      out += fmt::format("\\x{:02X}", static_cast<unsigned>(c));
    } else if (c <= 0xFFFF) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
    } else {
      out += fmt::format("\\U{:08X}", static_cast<unsigned>(c));
    }
  }
  return out + "\"";
}

}  // namespace

std::string python_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(x), std::chars_format::scientific);
  const std::string_view sci(buf, static_cast<std::size_t>(r.ptr - buf));
  const auto e = sci.find('e');
  std::string digits;
  for (char c : sci.substr(0, e)) {
    if (c != '.') digits += c;
  }
  const int exponent = std::stoi(std::string(sci.substr(e + 1)));
  const int decpt = exponent + 1;  // where the point goes, counted in digits
  const int n = static_cast<int>(digits.size());
  std::string out = std::signbit(x) ? "-" : "";
  if (decpt > -4 && decpt <= 16) {
    if (decpt <= 0) {
      out += "0." + std::string(static_cast<std::size_t>(-decpt), '0') + digits;
    } else if (decpt >= n) {
      out += digits + std::string(static_cast<std::size_t>(decpt - n), '0') + ".0";
    } else {
      out += digits.substr(0, static_cast<std::size_t>(decpt)) + "." +
             digits.substr(static_cast<std::size_t>(decpt));
    }
  } else {
    out += digits.substr(0, 1);
    if (n > 1) out += "." + digits.substr(1);
    out += fmt::format("e{}{:02d}", exponent < 0 ? '-' : '+', std::abs(exponent));
  }
  return out;
}

std::string yaml_float(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::string text = python_float(x);
  if (text.find('.') == std::string::npos) {
    if (const auto e = text.find('e'); e != std::string::npos) text.insert(e, ".0");
  }
  return text;
}

std::string yaml_string(std::string_view s, int indent) {
  const std::vector<Char> text = chars_of(s);
  if (s.empty()) return "''";
  const Analysis a = analyze(text, s);
  if (a.allow_plain && !resolves_to_non_string(std::string(s))) return std::string(s);
  if (a.allow_single_quoted) return single_quoted(text, s, indent);
  return double_quoted(text, s);
}

std::string python_repr(std::string_view s) {
  const bool has_single = s.find('\'') != std::string_view::npos;
  const char quote = has_single && s.find('"') == std::string_view::npos ? '"' : '\'';
  std::string out(1, quote);
  for (const auto& ch : chars_of(s)) {
    const char32_t c = ch.code;
    if (ch.invalid) {
      out += fmt::format("\\udc{:02x}", static_cast<unsigned>(c));  // Python's surrogateescape
    } else if (c == static_cast<char32_t>(quote) || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0)) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(c));
    } else {
      append_utf8(out, c);
    }
  }
  return out + quote;
}

std::size_t python_length(std::string_view s) { return chars_of(s).size(); }

std::string_view python_prefix(std::string_view s, std::size_t n) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < n && at < s.size(); ++i) at += next_char(s, at).bytes;
  return s.substr(0, at);
}

}  // namespace duo::message
