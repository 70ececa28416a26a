#pragma once
// A pseudo-terminal for an emulated serial device (the emulated Dynamixel bus, the emulated
// LDS-01): the device's program holds the master, the program under test opens the slave.

#include <termios.h>

#include <filesystem>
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
//! the hang-up. With a `link`, a symlink there (replacing whatever was) points to the slave:
//! the stable name the program under test opens. Throws std::system_error (openpty) or
//! std::runtime_error (the link; the pty is closed again), naming `what`.
RawPty open_raw_pty(speed_t speed, const std::filesystem::path& link, const std::string& what);
//! Closes both ends (those still open) and removes `link` when given; `pty` is left closed.
void close_raw_pty(RawPty& pty, const std::filesystem::path& link);

}  // namespace duo::common
