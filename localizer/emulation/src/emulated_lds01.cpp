#include "duo/lds_emulation/emulated_lds01.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "duo/common/pty.hpp"

namespace duo::localizer {
namespace {

std::uint16_t speed_field(double rpm) {
  const double field = std::round(rpm * 10.0);
  if (!(field > 0 && field <= 65535)) {
    throw std::invalid_argument("emulated LDS-01: rpm must be in (0, 6553.5], got " +
                                std::to_string(rpm));
  }
  return static_cast<std::uint16_t>(field);
}

}  // namespace

EmulatedLds01::EmulatedLds01(EmulatedLds01Options options)
    : options_(std::move(options)), speed_(speed_field(options_.rpm)) {
  streaming_.store(options_.streaming);
  open_pty();
  thread_ = std::thread([this] { serve(); });
}

EmulatedLds01::~EmulatedLds01() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  close_pty();
}

void EmulatedLds01::open_pty() {
  const common::RawPty pty = common::open_raw_pty(B230400, options_.link, "emulated LDS-01");
  std::lock_guard lock(pty_mutex_);
  master_ = pty.master;
  slave_keepalive_ = pty.slave;
  slave_path_ = pty.slave_path;
}

void EmulatedLds01::close_pty() {
  std::lock_guard lock(pty_mutex_);
  common::RawPty pty{master_, slave_keepalive_, slave_path_};
  common::close_raw_pty(pty, options_.link);
  master_ = pty.master;
  slave_keepalive_ = pty.slave;
}

std::string EmulatedLds01::port() const {
  if (!options_.link.empty()) return options_.link.string();
  return slave_path();
}

std::string EmulatedLds01::slave_path() const {
  std::lock_guard lock(pty_mutex_);
  return slave_path_;
}

void EmulatedLds01::unplug() {
  streaming_.store(false);
  close_pty();
}

void EmulatedLds01::plug() {
  if (plugged()) return;
  streaming_.store(false);
  open_pty();
}

bool EmulatedLds01::plugged() const {
  std::lock_guard lock(pty_mutex_);
  return master_ >= 0;
}

void EmulatedLds01::set_rpm(double rpm) {
  const std::uint16_t field = speed_field(rpm);
  std::lock_guard lock(push_mutex_);
  speed_ = field;
}

int EmulatedLds01::next_index() const {
  std::lock_guard lock(push_mutex_);
  return next_;
}

EmulatedLds01Stats EmulatedLds01::stats() const {
  std::lock_guard lock(push_mutex_);
  return stats_;
}

void EmulatedLds01::push(const Reading& reading) {
  std::lock_guard lock(push_mutex_);
  ++stats_.readings;
  pending_[static_cast<std::size_t>(next_ % lds01::kReadingsPerPacket)] = reading;
  const int index = next_;
  next_ = (next_ + 1) % kReadingsPerRevolution;
  if (index % lds01::kReadingsPerPacket != lds01::kReadingsPerPacket - 1) return;
  if (!streaming_.load()) {
    ++stats_.packets_silent;
    return;
  }
  write_packet(lds01::encode_packet(index / lds01::kReadingsPerPacket, speed_, pending_));
}

void EmulatedLds01::write_packet(const lds01::PacketBytes& packet) {
  std::lock_guard lock(pty_mutex_);
  if (master_ < 0) {
    ++stats_.packets_dropped;  // unplugged: the bytes go nowhere
    return;
  }
  // Never blocks the pusher (the simulator's physics thread): what the pty cannot take now is
  // lost, as a real scanner's bytes are when nobody reads the USB adapter.
  std::size_t done = 0;
  while (done < packet.size()) {
    const ssize_t n = ::write(master_, packet.data() + done, packet.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  stats_.bytes_out += done;
  if (done == packet.size()) {
    ++stats_.packets_sent;
  } else {
    ++stats_.packets_dropped;
  }
}

void EmulatedLds01::serve() {
  std::uint8_t buf[256];
  while (!stop_.load()) {
    int fd;
    {
      std::lock_guard lock(pty_mutex_);
      fd = master_;
    }
    if (fd < 0) {
      // Unplugged: nothing to listen to; look again shortly (the emulator's idle loop).
      ::poll(nullptr, 0, 5);
      continue;
    }
    pollfd pfd{fd, POLLIN, 0};
    // The fd may be closed by unplug() meanwhile: poll then reports POLLNVAL, and the read
    // fails; the next round sees master_ < 0.
    if (::poll(&pfd, 1, 5) <= 0 || !(pfd.revents & POLLIN)) continue;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) continue;
    std::lock_guard lock(push_mutex_);
    for (ssize_t i = 0; i < n; ++i) {
      if (buf[i] == lds01::kStartCommand) {
        ++stats_.starts;
        streaming_.store(true);
      } else if (buf[i] == lds01::kStopCommand) {
        ++stats_.stops;
        streaming_.store(false);
      } else {
        ++stats_.other_bytes;
      }
    }
  }
}

}  // namespace duo::localizer
