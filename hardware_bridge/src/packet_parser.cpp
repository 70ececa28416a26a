#include "duo/hardware_bridge/packet_parser.hpp"

#include <algorithm>

#include "duo/hardware_bridge/crc.hpp"

namespace duo::hardware_bridge {

void PacketParser::feed(std::span<const std::uint8_t> bytes) {
  compact();
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void PacketParser::clear() {
  buffer_.clear();
  start_ = 0;
}

void PacketParser::compact() {
  if (start_ == 0) return;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
  start_ = 0;
}

std::optional<Packet> PacketParser::next() {
  static constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};
  while (true) {
    const std::size_t available = buffer_.size() - start_;
    if (available < 4) {
      // Keep a possible header prefix; anything else before it is garbage already counted.
      return std::nullopt;
    }
    const auto begin = buffer_.begin() + static_cast<std::ptrdiff_t>(start_);
    const auto found = std::search(begin, buffer_.end(), std::begin(kHeader), std::end(kHeader));
    if (found == buffer_.end()) {
      // No header: everything but a trailing partial header is garbage.
      std::size_t keep = 0;
      for (std::size_t k = 3; k > 0; --k) {
        if (available >= k && std::equal(buffer_.end() - static_cast<std::ptrdiff_t>(k),
                                         buffer_.end(), std::begin(kHeader))) {
          keep = k;
          break;
        }
      }
      stats_.discarded_bytes += available - keep;
      start_ = buffer_.size() - keep;
      return std::nullopt;
    }
    const auto skipped = static_cast<std::size_t>(found - begin);
    stats_.discarded_bytes += skipped;
    start_ += skipped;

    if (buffer_.size() - start_ < kHeaderSize) return std::nullopt;
    const std::uint8_t* p = buffer_.data() + start_;
    const std::size_t length = p[5] | (std::size_t{p[6]} << 8);
    if (length < 3 || length > kMaxLength) {
      ++stats_.bad_lengths;
      ++stats_.discarded_bytes;
      ++start_;  // not a packet: look for the next header after this one's first byte
      continue;
    }
    const std::size_t total = kHeaderSize + length;
    if (buffer_.size() - start_ < total) return std::nullopt;

    const std::uint16_t expected = crc16(std::span(p, total - 2));
    const std::uint16_t got = static_cast<std::uint16_t>(p[total - 2] | (p[total - 1] << 8));
    if (expected != got) {
      ++stats_.crc_errors;
      ++stats_.discarded_bytes;
      ++start_;
      continue;
    }

    Packet packet;
    packet.id = p[4];
    packet.instruction = static_cast<Instruction>(p[7]);
    packet.wire.assign(p, p + total);
    const std::span<const std::uint8_t> params(p + 8, total - 10);
    const bool fast_sync_reply =
        packet.id == kBroadcastId && packet.instruction == Instruction::kStatus;
    if (fast_sync_reply) {
      packet.params.assign(params.begin(), params.end());
    } else {
      packet.params = unstuff(params);
    }
    start_ += total;
    ++stats_.packets;
    if (start_ == buffer_.size()) clear();
    return packet;
  }
}

}  // namespace duo::hardware_bridge
