#include "environment.hpp"

#include <unistd.h>

#include <stdexcept>

#include "duo/common/input.hpp"

namespace duo::cli::demo {
namespace fs = std::filesystem;

namespace {
constexpr int kFirstDomain = 10;
constexpr int kLastDomain = 99;
}  // namespace

fs::path program_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the duo program's directory: " + ec.message());
  return exe.parent_path();
}

fs::path find_scenario(const std::string& given) {
  const fs::path p(given);
  // What exists is the reader's to refuse (a directory, an unreadable file), in its words.
  std::error_code ec;
  if (fs::exists(p, ec)) return p;
  if (p.is_relative()) {
    // build/bin/duo finds the tree's scenarios/, /usr/bin/duo the package's
    // /usr/share/tetherduo/scenarios/ (tetherduo-tools).
    const fs::path in_tree = program_dir().parent_path().parent_path() / p;
    if (fs::exists(in_tree, ec)) return in_tree;
    const fs::path installed = program_dir().parent_path() / "share" / "tetherduo" / p;
    if (fs::exists(installed, ec)) return installed;
    throw std::invalid_argument(input::path_message(
        p, "no such file, here (" + input::printable_path(fs::current_path() / p) +
               "), in the tree (" + input::printable_path(in_tree) + ") or installed (" +
               input::printable_path(installed) +
               "): run from the repository root or give its path"));
  }
  throw std::invalid_argument(input::path_message(p, "no such file"));
}

}  // namespace duo::cli::demo
