#pragma once
// The LDS-01 (HLS-LFCD2) laser scanner on the wire (/work/shared/lidar/notes.md,
// docs/localization.md "The LDS-01 scanner"): 42-byte packets, 60 a revolution, and an
// incremental decoder that turns a byte stream in chunks of any size into Revolutions.
//
// The decoder never reads the checksum (ROBOTIS's driver does not, and its rule is not
// documented): it finds packets by their sync byte and index and refuses impossible values.
// encode_packet writes a checksum of our own (packet_checksum) so an emulator's bytes are
// complete; nothing depends on it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "duo/localizer/revolution.hpp"

namespace duo::localizer {
namespace lds01 {

inline constexpr std::uint8_t kSync = 0xFA;
inline constexpr std::uint8_t kIndexBase = 0xA0;  // byte 1 of packet k: 0xA0 + k
inline constexpr std::size_t kPacketSize = 42;
inline constexpr int kPacketsPerRevolution = 60;
inline constexpr int kReadingsPerPacket = 6;
inline constexpr std::size_t kRevolutionBytes = kPacketSize * kPacketsPerRevolution;  // 2520
inline constexpr int kBaud = 230400;
inline constexpr double kByteTime = 10.0 / kBaud;  // [s] start, 8 data and stop bits
inline constexpr double kPacketTransferTime = kPacketSize * kByteTime;  // [s] 1.82 ms
inline constexpr std::uint8_t kStartCommand = 'b';                      // motor and stream on
inline constexpr std::uint8_t kStopCommand = 'e';                       // motor and stream off

// What a packet may plausibly carry; anything else is a corrupt or misaligned packet, refused
// whole. The motor turns at 300 rpm under its own speed control: far outside is no scan.
inline constexpr double kMinRpm = 100.0;
inline constexpr double kMaxRpm = 600.0;
//! [mm] Ranges up to here are kept (Revolution::valid then drops those outside kMinRange ..
//! kMaxRange); a larger one, beyond anything the sensor measures, refuses the packet.
inline constexpr std::uint16_t kMaxPlausibleRangeMm = 10000;

//! One reading as the scanner sends it.
struct RawReading {
  std::uint16_t intensity{0};
  std::uint16_t range_mm{0};  // 0: no return
  bool operator==(const RawReading&) const = default;
};

//! One decoded packet.
struct Packet {
  int index{0};            // k = 0..59: readings 6k .. 6k+5
  std::uint16_t speed{0};  // the motor speed field: rpm * 10
  std::array<RawReading, kReadingsPerPacket> readings{};
  double rpm() const { return speed / 10.0; }
  bool operator==(const Packet&) const = default;
};

using PacketBytes = std::array<std::uint8_t, kPacketSize>;

//! Our checksum rule (the scanner's own is not documented, and no decoder here checks it):
//! the sum of bytes 0..39 modulo 65536, written little-endian in bytes 40-41.
std::uint16_t packet_checksum(std::span<const std::uint8_t> first_40_bytes);

//! Packet k's bytes (k in 0..59, else std::invalid_argument) with `speed` (rpm * 10) and six
//! readings, the checksum by packet_checksum.
PacketBytes encode_packet(int index, std::uint16_t speed,
                          const std::array<RawReading, kReadingsPerPacket>& readings);
//! The same from readings in metres: a range is rounded to millimetres; 0, a negative or a
//! non-finite range is 0 (no return), one beyond 65.535 m is clamped.
PacketBytes encode_packet(int index, std::uint16_t speed,
                          const std::array<Reading, kReadingsPerPacket>& readings);
RawReading to_raw(const Reading& reading);

//! Why decode_packet refused 42 bytes.
enum class PacketFault { kNone, kSync, kIndex, kSpeed, kRange };

//! The packet in `bytes` (exactly kPacketSize), or nullopt with why in `fault`: a wrong sync
//! or index byte, a motor speed outside kMinRpm .. kMaxRpm, a range above
//! kMaxPlausibleRangeMm. The checksum is not looked at.
std::optional<Packet> decode_packet(std::span<const std::uint8_t> bytes,
                                    PacketFault* fault = nullptr);

}  // namespace lds01

struct Lds01DecoderOptions {
  //! A revolution missing more packets than this is dropped (counted in revolutions_cut)
  //! rather than handed on: the first, partial one after a start, or one cut by an outage.
  int max_missing_packets{10};
};

//! Counters since construction (reset() keeps them). Every byte fed is in exactly one of:
//! a decoded packet (kPacketSize * packets), bytes_skipped, or still buffered.
struct Lds01DecoderStats {
  std::uint64_t bytes_in{0};
  std::uint64_t bytes_skipped{0};      // garbage, cut packets, refused packets' sync bytes
  std::uint64_t packets{0};            // well-formed packets decoded (duplicates included)
  std::uint64_t packets_rejected{0};   // a sync and an index, but impossible values or cut
  std::uint64_t packets_duplicate{0};  // the index just received again: dropped
  std::uint64_t packets_missing{0};    // never received, in the revolutions emitted
  std::uint64_t revolutions{0};        // emitted
  std::uint64_t revolutions_cut{0};    // ended with too many packets missing: dropped
};

//! Bytes in, Revolutions out. Not thread-safe (one reader feeds it).
//!
//! A revolution is emitted when its packet 59 arrives, or, when 59 never came, when a packet
//! of the next revolution does (an index not above the last one, or one that arrives more
//! than half a revolution later than its index says). Its readings are in metres as sent
//! (0 = no return; out-of-range values are kept, Revolution::valid decides), a missing
//! packet's readings are 0. rpm is the mean of its packets' speed fields / 10, period 60/rpm.
//! start_time (reading 0's instant on the host clock): each packet gives an estimate, the
//! instant its last byte arrived (the chunk's arrival time minus the byte times of the chunk's
//! bytes after it) minus its transfer time (42 bytes at 230400 baud) minus the 6k+5 reading
//! intervals (period/360) before its last reading; a byte only ever arrives late (USB
//! latency, scheduling), so start_time is the earliest of these estimates.
class Lds01Decoder {
 public:
  explicit Lds01Decoder(Lds01DecoderOptions options = {});

  //! `bytes` arrived at host time `arrival` [s] (when the read returned, i.e. when its last
  //! byte was there, or later). Returns the revolutions these bytes completed, in order.
  std::vector<Revolution> feed(std::span<const std::uint8_t> bytes, double arrival);
  //! Forgets the buffered bytes (counted skipped) and the revolution under way (counted cut
  //! when it has any packet): after the port was reopened the stream starts afresh.
  void reset();

  const Lds01DecoderStats& stats() const { return stats_; }
  std::size_t buffered() const { return buffer_.size(); }

 private:
  // The revolution being assembled.
  struct Assembly {
    std::array<bool, lds01::kPacketsPerRevolution> received{};
    Revolution revolution;
    int count{0};
    int last_index{-1};
    double last_end{0};          // the last packet's estimated end [s]
    std::uint64_t speed_sum{0};  // of the speed fields: their mean is exact
    double start_estimate{0};
  };

  void accept(const lds01::Packet& packet, double end_time, std::vector<Revolution>& out);
  void finish(std::vector<Revolution>& out);
  // Whether the candidate at buffer_[at], of index k, holds a sync followed by index k or
  // k + 1: a packet cut short (or a false sync in garbage) followed at once by a real one,
  // whose offset it returns. In a whole packet that takes an intensity of 0xA0FA or more.
  // A packet whose last byte is a sync waits for the byte after it (at most one packet's
  // interval) to tell a checksum byte of 0xFA from a packet cut by one byte.
  std::optional<std::size_t> inner_sync(std::size_t at, int index) const;

  Lds01DecoderOptions options_;
  Lds01DecoderStats stats_;
  std::vector<std::uint8_t> buffer_;
  Assembly assembly_;
};

}  // namespace duo::localizer
