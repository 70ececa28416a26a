#include "duo/test/domain.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <random>
#include <stdexcept>
#include <string>

namespace duo::test {
namespace {
constexpr int kFirst = 100;  // leave low ids to people and the demo
constexpr int kLast = 230;
}  // namespace

DomainLease::DomainLease() {
  // Start at a random id so that concurrent claims rarely race on the same lock file.
  std::random_device rd;
  const int span = kLast - kFirst + 1;
  const int offset = static_cast<int>(rd() % static_cast<unsigned>(span));
  for (int k = 0; k < span; ++k) {
    const int id = kFirst + (offset + k) % span;
    const std::string path = "/tmp/tetherduo-test-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      id_ = id;
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id for the test in [100, 230]");
}

DomainLease::~DomainLease() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace duo::test
