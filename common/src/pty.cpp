#include "duo/common/pty.hpp"

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace duo::common {

RawPty open_raw_pty(speed_t speed, const std::filesystem::path& link, const std::string& what) {
  int master = -1;
  int slave = -1;
  char name[256] = {};
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) {
    throw std::system_error(errno, std::generic_category(), what + ": openpty");
  }
  struct termios tio {};
  tcgetattr(slave, &tio);
  cfmakeraw(&tio);
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  tcsetattr(slave, TCSANOW, &tio);
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  fcntl(master, F_SETFD, FD_CLOEXEC);
  fcntl(slave, F_SETFD, FD_CLOEXEC);
  RawPty pty{master, slave, name};
  if (!link.empty()) {
    std::error_code ec;
    std::filesystem::remove(link, ec);
    std::filesystem::create_symlink(name, link, ec);
    if (ec) {
      close_raw_pty(pty, {});
      throw std::runtime_error(what + ": cannot link " + link.string() + " -> " + name + ": " +
                               ec.message());
    }
  }
  return pty;
}

void close_raw_pty(RawPty& pty, const std::filesystem::path& link) {
  if (pty.master >= 0) ::close(pty.master);
  if (pty.slave >= 0) ::close(pty.slave);
  pty.master = -1;
  pty.slave = -1;
  if (!link.empty()) {
    std::error_code ec;
    std::filesystem::remove(link, ec);
  }
}

}  // namespace duo::common
