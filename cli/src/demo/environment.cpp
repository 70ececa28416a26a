#include "environment.hpp"

#include <fcntl.h>
#include <sys/file.h>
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

DomainClaim::DomainClaim() {
  for (int id = kFirstDomain; id <= kLastDomain; ++id) {
    const std::string path = "/tmp/tetherduo-demo-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      id_ = id;
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id in [10, 99] for the demo; pass --domain N");
}

DomainClaim::~DomainClaim() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace duo::cli::demo
