#include "duo/hardware_bridge/protocol.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "duo/hardware_bridge/crc.hpp"

namespace duo::hardware_bridge {

std::string to_string(Instruction instruction) {
  switch (instruction) {
    case Instruction::kPing:
      return "ping";
    case Instruction::kRead:
      return "read";
    case Instruction::kWrite:
      return "write";
    case Instruction::kRegWrite:
      return "reg write";
    case Instruction::kAction:
      return "action";
    case Instruction::kFactoryReset:
      return "factory reset";
    case Instruction::kReboot:
      return "reboot";
    case Instruction::kClear:
      return "clear";
    case Instruction::kStatus:
      return "status";
    case Instruction::kSyncRead:
      return "sync read";
    case Instruction::kSyncWrite:
      return "sync write";
    case Instruction::kFastSyncRead:
      return "fast sync read";
    case Instruction::kBulkRead:
      return "bulk read";
    case Instruction::kBulkWrite:
      return "bulk write";
    case Instruction::kFastBulkRead:
      return "fast bulk read";
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(instruction));
  return buf;
}

std::string to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kNone:
      return "ok";
    case ErrorCode::kResultFail:
      return "result fail";
    case ErrorCode::kInstruction:
      return "instruction error";
    case ErrorCode::kCrc:
      return "CRC error";
    case ErrorCode::kDataRange:
      return "data range error";
    case ErrorCode::kDataLength:
      return "data length error";
    case ErrorCode::kDataLimit:
      return "data limit error";
    case ErrorCode::kAccess:
      return "access error";
  }
  return "error code " + std::to_string(static_cast<int>(code));
}

StatusError StatusError::from_byte(std::uint8_t byte) {
  return {(byte & 0x80) != 0, static_cast<ErrorCode>(byte & 0x7F)};
}

std::uint8_t StatusError::to_byte() const {
  return static_cast<std::uint8_t>((alert ? 0x80 : 0x00) |
                                   (static_cast<std::uint8_t>(code) & 0x7F));
}

Bytes stuff(std::span<const std::uint8_t> region) {
  Bytes out;
  out.reserve(region.size() + region.size() / 3 + 1);
  std::size_t i = 0;
  while (i < region.size()) {
    if (i + 2 < region.size() && region[i] == 0xFF && region[i + 1] == 0xFF &&
        region[i + 2] == 0xFD) {
      out.insert(out.end(), {0xFF, 0xFF, 0xFD, 0xFD});
      i += 3;
    } else {
      out.push_back(region[i++]);
    }
  }
  return out;
}

Bytes unstuff(std::span<const std::uint8_t> region) {
  Bytes out;
  out.reserve(region.size());
  std::size_t i = 0;
  while (i < region.size()) {
    if (i + 3 < region.size() && region[i] == 0xFF && region[i + 1] == 0xFF &&
        region[i + 2] == 0xFD && region[i + 3] == 0xFD) {
      out.insert(out.end(), {0xFF, 0xFF, 0xFD});
      i += 4;
    } else {
      out.push_back(region[i++]);
    }
  }
  return out;
}

namespace {

Bytes frame(std::uint8_t id, std::span<const std::uint8_t> body) {
  // body = INST + params, already stuffed when it must be.
  const std::size_t length = body.size() + 2;
  if (length > 0xFFFF) throw std::invalid_argument("packet too long: " + std::to_string(length));
  Bytes out{0xFF,
            0xFF,
            0xFD,
            0x00,
            id,
            static_cast<std::uint8_t>(length & 0xFF),
            static_cast<std::uint8_t>(length >> 8)};
  out.insert(out.end(), body.begin(), body.end());
  const std::uint16_t crc = crc16(out);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

void put16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

}  // namespace

Bytes make_packet(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params) {
  Bytes region;
  region.reserve(params.size() + 1);
  region.push_back(static_cast<std::uint8_t>(instruction));
  region.insert(region.end(), params.begin(), params.end());
  return frame(id, stuff(region));
}

Bytes make_status(std::uint8_t id, StatusError error, std::span<const std::uint8_t> data) {
  Bytes params;
  params.reserve(data.size() + 1);
  params.push_back(error.to_byte());
  params.insert(params.end(), data.begin(), data.end());
  return make_packet(id, Instruction::kStatus, params);
}

Bytes make_ping(std::uint8_t id) { return make_packet(id, Instruction::kPing, {}); }

Bytes make_read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Bytes p;
  put16(p, address);
  put16(p, length);
  return make_packet(id, Instruction::kRead, p);
}

Bytes make_write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  Bytes p;
  put16(p, address);
  p.insert(p.end(), data.begin(), data.end());
  return make_packet(id, Instruction::kWrite, p);
}

Bytes make_reboot(std::uint8_t id) { return make_packet(id, Instruction::kReboot, {}); }

namespace {
Bytes make_table_read(Instruction instruction, std::uint16_t address, std::uint16_t length,
                      std::span<const std::uint8_t> ids) {
  Bytes p;
  put16(p, address);
  put16(p, length);
  p.insert(p.end(), ids.begin(), ids.end());
  return make_packet(kBroadcastId, instruction, p);
}
}  // namespace

Bytes make_sync_read(std::uint16_t address, std::uint16_t length,
                     std::span<const std::uint8_t> ids) {
  return make_table_read(Instruction::kSyncRead, address, length, ids);
}

Bytes make_fast_sync_read(std::uint16_t address, std::uint16_t length,
                          std::span<const std::uint8_t> ids) {
  return make_table_read(Instruction::kFastSyncRead, address, length, ids);
}

Bytes make_sync_write(std::uint16_t address, std::uint16_t length,
                      std::span<const SyncWriteItem> items) {
  Bytes p;
  put16(p, address);
  put16(p, length);
  for (const auto& item : items) {
    if (item.data.size() != length) {
      throw std::invalid_argument("sync write: ID " + std::to_string(item.id) + " has " +
                                  std::to_string(item.data.size()) + " bytes, expected " +
                                  std::to_string(length));
    }
    p.push_back(item.id);
    p.insert(p.end(), item.data.begin(), item.data.end());
  }
  return make_packet(kBroadcastId, Instruction::kSyncWrite, p);
}

Bytes make_bulk_read(std::span<const BulkReadItem> items) {
  Bytes p;
  for (const auto& item : items) {
    p.push_back(item.id);
    put16(p, item.address);
    put16(p, item.length);
  }
  return make_packet(kBroadcastId, Instruction::kBulkRead, p);
}

Bytes make_fast_sync_status(std::uint16_t length, std::span<const FastSyncEntry> entries) {
  if (entries.empty()) throw std::invalid_argument("fast sync status: no servos");
  const std::size_t len = 1 + entries.size() * (length + 4u);
  if (len > 0xFFFF) throw std::invalid_argument("fast sync status: too long");
  Bytes out{0xFF,
            0xFF,
            0xFD,
            0x00,
            kBroadcastId,
            static_cast<std::uint8_t>(len & 0xFF),
            static_cast<std::uint8_t>(len >> 8),
            static_cast<std::uint8_t>(Instruction::kStatus)};
  // Not stuffed: the servos append their shares one after the other, each closing its share
  // with the running CRC over everything on the wire so far.
  for (const auto& e : entries) {
    if (e.data.size() != length) {
      throw std::invalid_argument("fast sync status: ID " + std::to_string(e.id) + " has " +
                                  std::to_string(e.data.size()) + " bytes, expected " +
                                  std::to_string(length));
    }
    out.push_back(e.error.to_byte());
    out.push_back(e.id);
    out.insert(out.end(), e.data.begin(), e.data.end());
    const std::uint16_t crc = crc16(out);
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
  }
  return out;
}

std::optional<Status> decode_status(const Packet& packet) {
  if (packet.instruction != Instruction::kStatus || packet.params.empty()) return std::nullopt;
  Status s;
  s.id = packet.id;
  s.error = StatusError::from_byte(packet.params[0]);
  s.data.assign(packet.params.begin() + 1, packet.params.end());
  return s;
}

std::optional<std::vector<FastSyncEntry>> decode_fast_sync_status(const Packet& packet,
                                                                  std::uint16_t length,
                                                                  std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<std::vector<FastSyncEntry>> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (packet.id != kBroadcastId || packet.instruction != Instruction::kStatus) {
    return fail("not a status packet from the broadcast ID");
  }
  const std::size_t share = length + 4u;  // ERR ID DATA CRC_L CRC_H
  // The wire: header (7) + INST (1) + shares; the packet CRC is the last share's CRC.
  const Bytes& w = packet.wire;
  if (w.size() < kHeaderSize + 1 || (w.size() - kHeaderSize - 1) % share != 0 ||
      w.size() == kHeaderSize + 1) {
    return fail("length " + std::to_string(w.size()) + " is not 8 + n*" + std::to_string(share));
  }
  const std::size_t n = (w.size() - kHeaderSize - 1) / share;
  std::vector<FastSyncEntry> entries;
  entries.reserve(n);
  std::size_t pos = kHeaderSize + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t crc_at = pos + 2 + length;
    const std::uint16_t expected = crc16(std::span(w.data(), crc_at));
    const std::uint16_t got = static_cast<std::uint16_t>(w[crc_at] | (w[crc_at + 1] << 8));
    if (expected != got) return fail("CRC of servo share " + std::to_string(i) + " is wrong");
    FastSyncEntry e;
    e.error = StatusError::from_byte(w[pos]);
    e.id = w[pos + 1];
    e.data.assign(w.begin() + static_cast<std::ptrdiff_t>(pos + 2),
                  w.begin() + static_cast<std::ptrdiff_t>(crc_at));
    entries.push_back(std::move(e));
    pos = crc_at + 2;
  }
  return entries;
}

Bytes le_bytes(std::uint32_t value, std::size_t size) {
  Bytes out(size);
  for (std::size_t i = 0; i < size; ++i) out[i] = static_cast<std::uint8_t>(value >> (8 * i));
  return out;
}

std::uint32_t le_value(std::span<const std::uint8_t> bytes) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < bytes.size() && i < 4; ++i) v |= std::uint32_t{bytes[i]} << (8 * i);
  return v;
}

std::string to_hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve(bytes.size() * 3);
  char buf[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02X", bytes[i]);
    if (i) out.push_back(' ');
    out += buf;
  }
  return out;
}

Bytes from_hex(const std::string& text) {
  std::istringstream in(text);
  std::string token;
  Bytes out;
  while (in >> token) {
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(token, &used, 16);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || token.size() > 2 || v > 0xFF) {
      throw std::invalid_argument("not a hex byte: '" + token + "'");
    }
    out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

}  // namespace duo::hardware_bridge
