#include "duo/common/pty.hpp"

#include <fcntl.h>
#include <pty.h>

#include <cerrno>
#include <system_error>

namespace duo::common {

RawPty open_raw_pty(speed_t speed, const std::string& what) {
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
  return {master, slave, name};
}

}  // namespace duo::common
