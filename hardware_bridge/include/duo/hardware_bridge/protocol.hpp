#pragma once
// Dynamixel Protocol 2.0 packets: building instruction and status packets, byte stuffing, the
// error byte, and decoding the replies of the instructions the bridge uses.
//
// Wire format: FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAMS... | CRC_L CRC_H, where LEN
// counts INST + PARAMS + CRC after stuffing, and the CRC covers everything before it.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace duo::hardware_bridge {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxServoId = 0xFC;  // 253 is reserved, 254 broadcast
inline constexpr std::size_t kHeaderSize = 7;      // FF FF FD 00 ID LEN_L LEN_H
//! The largest LEN the parser accepts. The XM430's receive buffer is 1 KiB-ish; anything
//! longer is garbage that happens to start with a header.
inline constexpr std::size_t kMaxLength = 1024;

enum class Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kFactoryReset = 0x06,
  kReboot = 0x08,
  kClear = 0x10,
  kStatus = 0x55,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
  kFastSyncRead = 0x8A,
  kBulkRead = 0x92,
  kBulkWrite = 0x93,
  kFastBulkRead = 0x9A,
};
std::string to_string(Instruction instruction);

//! The error byte of a status packet: bit 7 is the hardware alert, bits 0-6 the error code.
enum class ErrorCode : std::uint8_t {
  kNone = 0,
  kResultFail = 1,
  kInstruction = 2,
  kCrc = 3,
  kDataRange = 4,
  kDataLength = 5,
  kDataLimit = 6,
  kAccess = 7,
};
std::string to_string(ErrorCode code);

struct StatusError {
  bool alert{false};  // a Hardware Error Status bit is set: read address 70, clear by Reboot
  ErrorCode code{ErrorCode::kNone};

  static StatusError from_byte(std::uint8_t byte);
  std::uint8_t to_byte() const;
  bool ok() const { return code == ErrorCode::kNone; }
  bool operator==(const StatusError&) const = default;
};

//! One packet as it travels: `params` is unstuffed (for a status packet it starts with the
//! error byte), `wire` the exact bytes including header and CRC.
struct Packet {
  std::uint8_t id{0};
  Instruction instruction{Instruction::kPing};
  Bytes params;
  Bytes wire;
};

// --- byte stuffing ----------------------------------------------------------------------------

//! Every FF FF FD in `region` becomes FF FF FD FD (also in short packets).
Bytes stuff(std::span<const std::uint8_t> region);
//! The inverse: every FF FF FD FD becomes FF FF FD.
Bytes unstuff(std::span<const std::uint8_t> region);

// --- building ---------------------------------------------------------------------------------

//! A complete packet: header, stuffed INST+params, CRC.
Bytes make_packet(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params);
//! A status packet (instruction 0x55) with the error byte and data.
Bytes make_status(std::uint8_t id, StatusError error, std::span<const std::uint8_t> data);

Bytes make_ping(std::uint8_t id);
Bytes make_read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
Bytes make_write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
Bytes make_reboot(std::uint8_t id);
Bytes make_sync_read(std::uint16_t address, std::uint16_t length,
                     std::span<const std::uint8_t> ids);
Bytes make_fast_sync_read(std::uint16_t address, std::uint16_t length,
                          std::span<const std::uint8_t> ids);

//! One servo's share of a Sync Write: `data` must be the common length.
struct SyncWriteItem {
  std::uint8_t id{0};
  Bytes data;
};
//! Throws std::invalid_argument when an item's data length differs from `length`.
Bytes make_sync_write(std::uint16_t address, std::uint16_t length,
                      std::span<const SyncWriteItem> items);

struct BulkReadItem {
  std::uint8_t id{0};
  std::uint16_t address{0};
  std::uint16_t length{0};
};
Bytes make_bulk_read(std::span<const BulkReadItem> items);

//! The Fast Sync Read reply for servos that all answered (what the servos put on the wire
//! together): one status packet from 0xFE with per-servo ERR ID DATA CRC, not stuffed.
struct FastSyncEntry {
  std::uint8_t id{0};
  StatusError error;
  Bytes data;
};
//! Throws std::invalid_argument when an entry's data length differs from `length`.
Bytes make_fast_sync_status(std::uint16_t length, std::span<const FastSyncEntry> entries);

// --- decoding ---------------------------------------------------------------------------------

//! A status packet's content. `data` excludes the error byte.
struct Status {
  std::uint8_t id{0};
  StatusError error;
  Bytes data;
};
//! nullopt when `packet` is not a status packet or has no error byte.
std::optional<Status> decode_status(const Packet& packet);

//! Splits a Fast Sync Read reply into its servos, checking every per-servo running CRC.
//! nullopt (with `why` set) when the layout or a CRC is wrong.
std::optional<std::vector<FastSyncEntry>> decode_fast_sync_status(const Packet& packet,
                                                                  std::uint16_t length,
                                                                  std::string* why = nullptr);

// --- little-endian helpers (the control table is little-endian) ------------------------------

Bytes le_bytes(std::uint32_t value, std::size_t size);
std::uint32_t le_value(std::span<const std::uint8_t> bytes);
inline std::int32_t le_signed(std::span<const std::uint8_t> bytes) {
  const std::uint32_t v = le_value(bytes);
  if (bytes.size() == 2) return static_cast<std::int16_t>(v);
  if (bytes.size() == 1) return static_cast<std::int8_t>(v);
  return static_cast<std::int32_t>(v);
}

//! "FF FF FD 00 ..." for logs and test messages.
std::string to_hex(std::span<const std::uint8_t> bytes);
//! Parses "FF FF FD 00 ..." (whitespace-separated hex). Throws std::invalid_argument.
Bytes from_hex(const std::string& text);

}  // namespace duo::hardware_bridge
