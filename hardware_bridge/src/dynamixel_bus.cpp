#include "duo/hardware_bridge/dynamixel_bus.hpp"

#include <algorithm>
#include <cmath>

namespace duo::hardware_bridge {

DynamixelBus::DynamixelBus(std::unique_ptr<SerialPort> port, std::chrono::microseconds margin)
    : port_(std::move(port)), reply_margin_(margin) {}

void DynamixelBus::send(const Bytes& packet) {
  port_->write(packet);
  counters_.bytes_out += packet.size();
}

std::optional<Packet> DynamixelBus::receive(std::chrono::steady_clock::time_point deadline) {
  std::uint8_t buf[512];
  while (true) {
    if (auto packet = parser_.next()) return packet;
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    const std::size_t n = port_->read(buf, left);
    counters_.bytes_in += n;
    if (n > 0) parser_.feed(std::span(buf, n));
  }
}

std::chrono::microseconds DynamixelBus::reply_timeout(std::size_t sent_bytes,
                                                      std::size_t reply_bytes) const {
  const double wire = static_cast<double>(sent_bytes + reply_bytes) * port_->byte_time();
  return std::chrono::microseconds(static_cast<std::int64_t>(std::ceil(wire * 1e6))) +
         reply_margin_;
}

std::optional<Status> DynamixelBus::transact(const Bytes& packet, std::uint8_t id,
                                             std::size_t reply_data,
                                             std::chrono::microseconds min_wait) {
  flush();
  send(packet);
  // A status packet: header 7 + INST + ERR + data + CRC 2.
  const auto wait = std::max(reply_timeout(packet.size(), 11 + reply_data), min_wait);
  const auto deadline = std::chrono::steady_clock::now() + wait;
  while (auto reply = receive(deadline)) {
    auto status = decode_status(*reply);
    if (status && status->id == id && (status->data.size() == reply_data || !status->error.ok())) {
      return status;
    }
  }
  ++counters_.timeouts;
  flush();
  return std::nullopt;
}

void DynamixelBus::flush() {
  parser_.clear();
  port_->discard_input();
}

BusCounters DynamixelBus::counters() const {
  BusCounters c = counters_;
  c.crc_errors = parser_.stats().crc_errors;
  c.garbage_bytes = parser_.stats().discarded_bytes;
  return c;
}

}  // namespace duo::hardware_bridge
