#pragma once
// A streaming Protocol 2.0 parser: bytes in, whole CRC-checked packets out. It resynchronises
// on garbage, split reads, stray bytes and bad CRCs, and never reads past its buffer.

#include <cstdint>
#include <optional>
#include <span>

#include "duo/hardware_bridge/protocol.hpp"

namespace duo::hardware_bridge {

struct ParserStats {
  std::uint64_t packets{0};
  std::uint64_t discarded_bytes{0};  // bytes skipped while looking for a header
  std::uint64_t crc_errors{0};
  std::uint64_t bad_lengths{0};  // LEN below 3 or above kMaxLength
};

class PacketParser {
 public:
  //! Appends received bytes (any split: a byte at a time or many packets at once).
  void feed(std::span<const std::uint8_t> bytes);
  //! The next complete packet, or nullopt until more bytes arrive. Unstuffs the parameters,
  //! except in a Fast Sync Read reply (status from 0xFE), which the servos do not stuff.
  std::optional<Packet> next();
  //! Drops everything buffered (after a timeout the rest of a reply is worthless).
  void clear();
  std::size_t buffered() const { return buffer_.size() - start_; }
  const ParserStats& stats() const { return stats_; }

 private:
  void compact();

  Bytes buffer_;
  std::size_t start_{0};  // first unconsumed byte
  ParserStats stats_;
};

}  // namespace duo::hardware_bridge
