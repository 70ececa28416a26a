#include "duo/common/domain_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <random>
#include <stdexcept>

namespace duo::app {

DomainLock::DomainLock(int first, int last, const std::string& tag, bool spread) {
  const int span = last - first + 1;
  if (first < 0 || last > 232 || span <= 0) {
    throw std::invalid_argument("domain range [" + std::to_string(first) + ", " +
                                std::to_string(last) + "] is not within [0, 232]");
  }
  const int offset =
      spread ? static_cast<int>(std::random_device{}() % static_cast<unsigned>(span)) : 0;
  for (int k = 0; k < span; ++k) {
    const int id = first + (offset + k) % span;
    const std::string path = "/tmp/tetherduo-" + tag + "-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      id_ = id;
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain id in [" + std::to_string(first) + ", " +
                           std::to_string(last) + "] for " + tag);
}

DomainLock::~DomainLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace duo::app
