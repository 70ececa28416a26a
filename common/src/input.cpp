#include "duo/common/input.hpp"

#include <limits.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace duo::input {
namespace {

// The length of the UTF-8 sequence starting at `s[i]` when it is a valid one, else 0.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return n;
}

std::string hex_escape(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", c);
  return buf;
}

}  // namespace

std::string printable(std::string_view raw, std::size_t max_chars) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < raw.size();) {
    if (shown == max_chars) return out + "...";
    const auto c = static_cast<unsigned char>(raw[i]);
    if (c == '\n') {
      out += "\\n";
      ++i;
    } else if (c == '\t') {
      out += "\\t";
      ++i;
    } else if (c < 0x20 || c == 0x7F) {
      out += hex_escape(c);
      ++i;
    } else if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
    } else if (const std::size_t n = utf8_length(raw, i); n > 0) {
      out.append(raw.substr(i, n));
      i += n;
    } else {
      out += hex_escape(c);
      ++i;
    }
    ++shown;
  }
  return out;
}

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  // A whole number as written (a count, 1450 mm), else six significant digits.
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.6g", v);
  }
  return buf;
}

std::string file_problem(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "the name is empty";
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "is a directory, not a file";
  if (!fs::is_regular_file(st)) return "is not a regular file";
  if (::access(path.c_str(), R_OK) != 0) return "cannot be read";
  return "";
}

std::string output_problem(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "the name is empty";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "is a directory, not a file";
  const fs::path dir = fs::absolute(path, ec).parent_path();
  if (!fs::is_directory(dir, ec)) {
    return "its directory " + printable_path(dir) + " does not exist";
  }
  return "";
}

std::string printable_path(const std::filesystem::path& path) {
  return printable(path.string(), PATH_MAX);
}

std::string path_message(const std::filesystem::path& path, const std::string& problem) {
  if (problem.empty()) return "";
  return printable_path(path) + ": " + problem;
}

}  // namespace duo::input
