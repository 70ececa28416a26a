#pragma once
// The packaging tests drive cmake, cpack, dpkg-deb, lintian and systemd-analyze: one bash line
// each, with a deadline, and what it printed for the failure message.

#include <chrono>
#include <map>
#include <string>

#include "duo/test/process.hpp"

namespace duo::test {

inline RunResult sh(const std::string& command, std::chrono::milliseconds timeout,
                    std::map<std::string, std::string> env = {}) {
  return run({"/bin/bash", "-c", command}, timeout, std::move(env));
}

inline std::string printed(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "\n--- stderr\n" +
         r.err;
}

//! The first line of a command's output, without its newline.
inline std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

//! True when `program` is on the PATH.
inline bool have(const std::string& program) {
  return sh("command -v " + program + " >/dev/null", std::chrono::seconds(10)).exit_code == 0;
}

}  // namespace duo::test
