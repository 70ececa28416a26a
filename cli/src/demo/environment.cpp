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
    const fs::path in_tree = program_dir().parent_path().parent_path() / p;
    if (fs::exists(in_tree, ec)) return in_tree;
    throw std::invalid_argument(input::path_message(
        p, "no such file, here (" + input::printable((fs::current_path() / p).string()) +
               ") or in the tree (" + input::printable(in_tree.string()) +
               "): run from the repository root or give its path"));
  }
  throw std::invalid_argument(input::path_message(p, "no such file"));
}

}  // namespace duo::cli::demo
