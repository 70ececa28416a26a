#pragma once
// Packets over a serial line: send an instruction, collect the status packets it asks for
// within a deadline computed from the byte time, and count what went wrong.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "duo/hardware_bridge/packet_parser.hpp"
#include "duo/hardware_bridge/serial_port.hpp"

namespace duo::hardware_bridge {

struct BusCounters {
  std::uint64_t bytes_out{0};
  std::uint64_t bytes_in{0};
  std::uint64_t timeouts{0};    // an expected reply did not come (whole) in time
  std::uint64_t crc_errors{0};  // from the parser
  std::uint64_t garbage_bytes{0};
};

class DynamixelBus {
 public:
  //! `reply_margin` is added to the wire time of every exchange: USB latency, the servo's
  //! processing and the scheduler.
  DynamixelBus(std::unique_ptr<SerialPort> port, std::chrono::microseconds reply_margin);

  //! Sends `packet` (a whole instruction packet). Throws SerialError.
  void send(const Bytes& packet);
  //! The next packet, waiting at most until `deadline`. Throws SerialError on a hang-up.
  std::optional<Packet> receive(std::chrono::steady_clock::time_point deadline);
  //! How long to wait for `reply_bytes` after sending `sent_bytes`: wire time plus margin.
  std::chrono::microseconds reply_timeout(std::size_t sent_bytes, std::size_t reply_bytes) const;

  //! Sends an instruction to one servo and waits, at least `min_wait`, for its status packet
  //! with `reply_data` bytes (or an error code). Stale input is dropped first, and packets
  //! from other IDs or of another size (a late answer to an earlier question) are skipped.
  //! nullopt on timeout (counted).
  std::optional<Status> transact(const Bytes& packet, std::uint8_t id, std::size_t reply_data,
                                 std::chrono::microseconds min_wait = {});
  //! Drops whatever is buffered (after a timeout, so a late reply cannot be taken for the
  //! answer to the next question).
  void flush();
  void count_timeout() { ++counters_.timeouts; }

  BusCounters counters() const;
  SerialPort& port() { return *port_; }

 private:
  std::unique_ptr<SerialPort> port_;
  std::chrono::microseconds reply_margin_;
  PacketParser parser_;
  BusCounters counters_;
};

}  // namespace duo::hardware_bridge
