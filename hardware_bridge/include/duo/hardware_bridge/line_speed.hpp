#pragma once
// Arbitrary line speeds through termios2 (TCGETS2/TCSETS2 with BOTHER): 1M, 2M, 3M and 4M
// baud have no classic Bxxx constant on every libc. Kept apart because <asm/termbits.h>
// cannot be included together with <termios.h>. Public because the emulated bus
// (tetherduo::dynamixel_emulation) reads the baud a program set on its pty the same way.

namespace duo::hardware_bridge {

//! Puts the line raw (8N1, no flow control, no echo, VMIN=0/VTIME=0) at `baud`.
//! Returns 0 or an errno.
int set_raw_line(int fd, int baud);
//! The output speed the line is set to, or -1 with errno set. On a pty master this is the
//! slave's setting (Linux applies termios ioctls on a master to its slave).
int get_line_speed(int fd);

}  // namespace duo::hardware_bridge
