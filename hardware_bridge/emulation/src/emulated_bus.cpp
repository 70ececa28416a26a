#include "duo/dynamixel_emulation/emulated_bus.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "duo/common/log.hpp"
#include "duo/common/pty.hpp"
#include "duo/hardware_bridge/line_speed.hpp"
#include "duo/hardware_bridge/realtime.hpp"

namespace duo::hardware_bridge {

namespace {

std::uint16_t u16(const Bytes& p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}

//! A servo's status packet, its error byte carrying the alert bit when a hardware error is set.
Bytes status_packet(const EmulatedServo& s, ErrorCode code, const Bytes& data = {}) {
  return make_status(s.id(), s.status_error(code), data);
}

//! How many of the listed servos answer a Fast Sync Read: they answer in the listed order,
//! each after the one before, and the chain stops at the first one that is missing (or
//! silent by its Status Return Level).
std::size_t fast_sync_chain_length(const std::vector<EmulatedServo*>& listed) {
  std::size_t answered = 0;
  while (answered < listed.size() && listed[answered] &&
         listed[answered]->status_return_level() >= 1) {
    ++answered;
  }
  return answered;
}

//! Every listed servo's share of a Fast Sync Read reply; a missing servo's is zeros (the
//! caller cuts the reply before it).
std::vector<FastSyncEntry> fast_sync_entries(const std::vector<EmulatedServo*>& listed,
                                             std::uint16_t address, std::uint16_t length,
                                             std::chrono::nanoseconds now) {
  std::vector<FastSyncEntry> entries;
  for (auto* s : listed) {
    FastSyncEntry e;
    if (s) {
      auto r = s->read(address, length, now);
      e.id = s->id();
      e.error = s->status_error(r.error);
      e.data = r.error == ErrorCode::kNone ? std::move(r.data) : Bytes(length, 0);
    } else {
      e.data.assign(length, 0);
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

EmulatedBus::EmulatedBus(EmulatedBusOptions options)
    : options_(std::move(options)),
      clock_(options_.clock ? options_.clock : std::make_shared<SteadyEmulatorClock>()) {
  for (const auto& servo : options_.servos) {
    if (by_creation_id_.count(servo.id)) {
      throw std::invalid_argument("emulated bus: servo ID " + std::to_string(servo.id) +
                                  " given twice");
    }
    servos_.push_back(std::make_unique<EmulatedServo>(servo));
    by_creation_id_[servo.id] = servos_.back().get();
  }
  open_pty();
  thread_ = std::thread([this] { serve(); });
}

EmulatedBus::~EmulatedBus() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  close_pty();
}

void EmulatedBus::open_pty() {
  const common::RawPty pty = common::open_raw_pty(B1000000, options_.link, "emulated bus");
  std::lock_guard lock(pty_mutex_);
  master_ = pty.master;
  slave_keepalive_ = pty.slave;
  slave_path_ = pty.slave_path;
}

void EmulatedBus::close_pty() {
  std::lock_guard lock(pty_mutex_);
  common::RawPty pty{master_, slave_keepalive_, slave_path_};
  common::close_raw_pty(pty, options_.link);
  master_ = pty.master;
  slave_keepalive_ = pty.slave;
}

std::string EmulatedBus::port() const {
  if (!options_.link.empty()) return options_.link.string();
  return slave_path();
}

std::string EmulatedBus::slave_path() const {
  std::lock_guard lock(pty_mutex_);
  return slave_path_;
}

EmulatedServo& EmulatedBus::servo(std::uint8_t id) {
  const auto it = by_creation_id_.find(id);
  if (it == by_creation_id_.end()) {
    throw std::out_of_range("emulated bus: no servo was created with ID " + std::to_string(id));
  }
  return *it->second;
}

void EmulatedBus::unplug() { close_pty(); }

void EmulatedBus::plug() {
  if (plugged()) return;
  open_pty();
}

bool EmulatedBus::plugged() const {
  std::lock_guard lock(pty_mutex_);
  return master_ >= 0;
}

std::vector<ReceivedPacket> EmulatedBus::received() const {
  std::lock_guard lock(record_mutex_);
  return {received_.begin(), received_.end()};
}

void EmulatedBus::clear_received() {
  std::lock_guard lock(record_mutex_);
  received_.clear();
}

EmulatedBusStats EmulatedBus::stats() const {
  std::lock_guard lock(record_mutex_);
  return stats_;
}

bool EmulatedBus::baud_matches(const EmulatedServo& servo) const {
  const auto servo_baud = xm430::baud_from_code(servo.baud_code());
  const int line = line_baud_.load();
  if (!servo_baud) return false;
  // UARTs tolerate a few percent; anything further off is noise to the servo.
  return std::abs(line - *servo_baud) <= *servo_baud / 50;
}

EmulatedServo* EmulatedBus::find(std::uint8_t id) {
  for (auto& s : servos_) {
    if (s->responding() && s->id() == id && baud_matches(*s)) return s.get();
  }
  return nullptr;
}

void EmulatedBus::serve() {
  if (const auto why = set_realtime_priority(options_.realtime_priority); !why.empty()) {
    duo::log::get("emulator")->warn("emulated bus: no real-time priority: {}", why);
  }
  if (options_.on_serve_start) options_.on_serve_start();
  std::uint8_t buf[4096];
  while (!stop_.load()) {
    int fd;
    {
      std::lock_guard lock(pty_mutex_);
      fd = master_;
    }
    if (fd < 0) {
      // Unplugged: nothing to serve; check again shortly (this is the emulator's idle loop,
      // not a test waiting for something).
      ::poll(nullptr, 0, 1);
      continue;
    }
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 1);
    if (ready <= 0 || !(pfd.revents & POLLIN)) continue;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) continue;
    const auto now = clock_->now();
    line_baud_.store(get_line_speed(fd));
    std::uint64_t before_garbage;
    {
      std::lock_guard lock(record_mutex_);
      stats_.bytes_in += static_cast<std::uint64_t>(n);
      before_garbage = parser_.stats().discarded_bytes;
    }
    parser_.feed(std::span(buf, static_cast<std::size_t>(n)));
    while (auto packet = parser_.next()) {
      if (packet->instruction == Instruction::kStatus) continue;  // another device's reply
      {
        std::lock_guard lock(record_mutex_);
        ++stats_.packets_in;
        received_.push_back({now, *packet});
        while (received_.size() > options_.record_limit) received_.pop_front();
      }
      handle(*packet, now);
    }
    std::lock_guard lock(record_mutex_);
    stats_.garbage_bytes += parser_.stats().discarded_bytes - before_garbage;
  }
}

void EmulatedBus::send(const Bytes& bytes) {
  std::lock_guard lock(pty_mutex_);
  if (master_ < 0) return;
  std::size_t done = 0;
  int waits = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return;
    // The reader is not draining: give it up to ~20 ms, then drop the rest (a real bus
    // would have put the bytes on the wire regardless).
    pollfd pfd{master_, POLLOUT, 0};
    if (++waits > 20 || ::poll(&pfd, 1, 1) < 0) return;
  }
  std::lock_guard rlock(record_mutex_);
  stats_.bytes_out += bytes.size();
  ++stats_.packets_out;
}

void EmulatedBus::reply_after(EmulatedServo& servo, std::chrono::nanoseconds received,
                              const Bytes& bytes) {
  clock_->sleep_until(received + servo.return_delay());
  send(bytes);
}

void EmulatedBus::handle(const Packet& packet, std::chrono::nanoseconds now) {
  switch (packet.instruction) {
    case Instruction::kPing:
      return handle_ping(packet, now);
    case Instruction::kRead:
      return handle_read(packet, now);
    case Instruction::kWrite:
      return handle_write(packet, now);
    case Instruction::kReboot:
      return handle_reboot(packet, now);
    case Instruction::kSyncRead:
    case Instruction::kFastSyncRead:
      return handle_sync_read(packet, now);
    case Instruction::kSyncWrite:
      return handle_sync_write(packet, now);
    case Instruction::kBulkRead:
      return handle_bulk_read(packet, now);
    default:
      return handle_unsupported(packet, now);
  }
}

EmulatedServo* EmulatedBus::addressed_servo(const Packet& packet, std::chrono::nanoseconds now) {
  if (packet.id == kBroadcastId) return nullptr;
  auto* s = find(packet.id);
  if (s) s->note_instruction(now);
  return s;
}

void EmulatedBus::handle_ping(const Packet& packet, std::chrono::nanoseconds now) {
  if (packet.id == kBroadcastId) {
    // Every servo answers a broadcast ping; on a real bus they take turns in ID order.
    for (std::uint8_t id = 0; id <= kMaxServoId; ++id) {
      if (auto* s = find(id)) answer_ping(*s, now);
    }
  } else if (auto* s = find(packet.id)) {
    answer_ping(*s, now);
  }
}

void EmulatedBus::answer_ping(EmulatedServo& s, std::chrono::nanoseconds now) {
  s.note_instruction(now);
  const auto model = static_cast<std::uint16_t>(s.table_value(xm430::kModelNumber, 2));
  const Bytes data{static_cast<std::uint8_t>(model & 0xFF), static_cast<std::uint8_t>(model >> 8),
                   static_cast<std::uint8_t>(s.table_value(xm430::kFirmwareVersion, 1))};
  reply_after(s, now, status_packet(s, ErrorCode::kNone, data));
}

void EmulatedBus::handle_read(const Packet& packet, std::chrono::nanoseconds now) {
  auto* s = addressed_servo(packet, now);
  if (!s || s->status_return_level() < 1) return;
  const Bytes& p = packet.params;
  if (p.size() != 4) {
    reply_after(*s, now, status_packet(*s, ErrorCode::kDataLength));
    return;
  }
  const auto r = s->read(u16(p, 0), u16(p, 2), now);
  reply_after(*s, now, status_packet(*s, r.error, r.data));
}

void EmulatedBus::handle_write(const Packet& packet, std::chrono::nanoseconds now) {
  auto* s = addressed_servo(packet, now);
  if (!s) return;
  const Bytes& p = packet.params;
  const ErrorCode e =
      p.size() < 3 ? ErrorCode::kDataLength : s->write(u16(p, 0), std::span(p).subspan(2), now);
  if (s->status_return_level() >= 2) reply_after(*s, now, status_packet(*s, e));
}

void EmulatedBus::handle_reboot(const Packet& packet, std::chrono::nanoseconds now) {
  auto* s = addressed_servo(packet, now);
  if (!s) return;
  // The acknowledgement leaves before the servo restarts, as on the real one.
  if (s->status_return_level() >= 2) reply_after(*s, now, status_packet(*s, ErrorCode::kNone));
  s->reboot(now);
}

void EmulatedBus::handle_sync_read(const Packet& packet, std::chrono::nanoseconds now) {
  const Bytes& p = packet.params;
  if (packet.id != kBroadcastId || p.size() < 5) return;
  const std::uint16_t address = u16(p, 0);
  const std::uint16_t length = u16(p, 2);
  // One entry per listed ID, in the packet's order; null where no servo answers to it.
  std::vector<EmulatedServo*> listed;
  for (std::size_t i = 4; i < p.size(); ++i) listed.push_back(find(p[i]));
  for (auto* s : listed) {
    if (s) s->note_instruction(now);
  }
  if (packet.instruction == Instruction::kSyncRead) {
    answer_sync_read(listed, address, length, now);
  } else {
    answer_fast_sync_read(listed, address, length, now);
  }
}

void EmulatedBus::answer_sync_read(const std::vector<EmulatedServo*>& listed, std::uint16_t address,
                                   std::uint16_t length, std::chrono::nanoseconds now) {
  for (auto* s : listed) {
    if (!s || s->status_return_level() < 1) continue;
    const auto r = s->read(address, length, now);
    reply_after(*s, now, status_packet(*s, r.error, r.data));
  }
}

void EmulatedBus::answer_fast_sync_read(const std::vector<EmulatedServo*>& listed,
                                        std::uint16_t address, std::uint16_t length,
                                        std::chrono::nanoseconds now) {
  // Servos without it answer an instruction error; the rest say nothing, since the shared
  // reply cannot be built.
  bool all_support = true;
  for (auto* s : listed) {
    if (s && !s->supports_fast_sync_read()) {
      all_support = false;
      reply_after(*s, now, status_packet(*s, ErrorCode::kInstruction));
    }
  }
  if (!all_support) return;
  const std::size_t answered = fast_sync_chain_length(listed);
  if (answered == 0) return;
  Bytes wire = make_fast_sync_status(length, fast_sync_entries(listed, address, length, now));
  if (answered < listed.size()) {
    // A missing servo breaks the chain: the reply stops where its share would start.
    wire.resize(kHeaderSize + 1 + answered * (length + 4u));
  }
  reply_after(*listed.front(), now, wire);
}

void EmulatedBus::handle_sync_write(const Packet& packet, std::chrono::nanoseconds now) {
  const Bytes& p = packet.params;
  if (packet.id != kBroadcastId || p.size() < 4) return;
  const std::uint16_t address = u16(p, 0);
  const std::uint16_t length = u16(p, 2);
  if (length == 0 || (p.size() - 4) % (length + 1u) != 0) return;
  for (std::size_t i = 4; i + length < p.size() + 1; i += length + 1u) {
    if (auto* s = find(p[i])) {
      s->note_instruction(now);
      s->write(address, std::span(p).subspan(i + 1, length), now);
    }
  }
}

void EmulatedBus::handle_bulk_read(const Packet& packet, std::chrono::nanoseconds now) {
  const Bytes& p = packet.params;
  if (packet.id != kBroadcastId || p.empty() || p.size() % 5 != 0) return;
  for (std::size_t i = 0; i < p.size(); i += 5) {
    auto* s = find(p[i]);
    if (!s) continue;
    s->note_instruction(now);
    if (s->status_return_level() < 1) continue;
    const auto r = s->read(u16(p, i + 1), u16(p, i + 3), now);
    reply_after(*s, now, status_packet(*s, r.error, r.data));
  }
}

void EmulatedBus::handle_unsupported(const Packet& packet, std::chrono::nanoseconds now) {
  // An instruction these servos do not implement.
  auto* s = addressed_servo(packet, now);
  if (s && s->status_return_level() >= 2) {
    reply_after(*s, now, status_packet(*s, ErrorCode::kInstruction));
  }
}

}  // namespace duo::hardware_bridge
