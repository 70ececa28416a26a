#include "environment.hpp"

#include <unistd.h>

#include <stdexcept>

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
  if (fs::is_regular_file(p)) return p;
  if (p.is_relative()) {
    const fs::path in_tree = program_dir().parent_path().parent_path() / p;
    if (fs::is_regular_file(in_tree)) return in_tree;
    throw std::invalid_argument("scenario '" + given + "' not found: neither " +
                                (fs::current_path() / p).string() + " nor " + in_tree.string() +
                                " exists (run from the repository root or give its path)");
  }
  throw std::invalid_argument("scenario '" + given + "' not found");
}

}  // namespace duo::cli::demo
