#pragma once
// A pseudo-terminal for an emulated serial device (the emulated Dynamixel bus, the emulated
// LDS-01): the device's program holds the master, the program under test opens the slave.

#include <termios.h>

#include <string>

namespace duo::common {

struct RawPty {
  int master{-1};          // non-blocking, close-on-exec
  int slave{-1};           // kept open so the pty lives until the owner closes it
  std::string slave_path;  // /dev/pts/N
};

//! Opens a pty whose slave is raw from the start at `speed` (a termios B... constant): a line
//! discipline that echoes or maps CR would corrupt the bytes before the program under test has
//! configured its port. Both ends are close-on-exec: a child process holding the master would
//! keep the pty alive after its owner closed it, and the program under test would never see
//! the hang-up. Throws std::system_error naming `what`.
RawPty open_raw_pty(speed_t speed, const std::string& what);

}  // namespace duo::common
