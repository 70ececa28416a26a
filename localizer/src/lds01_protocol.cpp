#include "duo/localizer/lds01_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace duo::localizer {
namespace lds01 {
namespace {

std::uint16_t u16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

void put_u16(PacketBytes& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

constexpr std::size_t kReadingsOffset = 4;
constexpr std::size_t kReadingSize = 6;
constexpr std::size_t kChecksumOffset = 40;

}  // namespace

std::uint16_t packet_checksum(std::span<const std::uint8_t> first_40_bytes) {
  unsigned sum = 0;
  for (std::uint8_t b : first_40_bytes) sum += b;
  return static_cast<std::uint16_t>(sum & 0xFFFF);
}

RawReading to_raw(const Reading& reading) {
  RawReading raw{reading.intensity, 0};
  if (std::isfinite(reading.range) && reading.range > 0) {
    const double mm = std::round(reading.range * 1000.0);
    raw.range_mm = static_cast<std::uint16_t>(std::min(mm, 65535.0));
  }
  return raw;
}

PacketBytes encode_packet(int index, std::uint16_t speed,
                          const std::array<RawReading, kReadingsPerPacket>& readings) {
  if (index < 0 || index >= kPacketsPerRevolution) {
    throw std::invalid_argument("LDS-01 packet index must be in 0..59, got " +
                                std::to_string(index));
  }
  PacketBytes b{};
  b[0] = kSync;
  b[1] = static_cast<std::uint8_t>(kIndexBase + index);
  put_u16(b, 2, speed);
  for (std::size_t j = 0; j < readings.size(); ++j) {
    const std::size_t at = kReadingsOffset + j * kReadingSize;
    put_u16(b, at, readings[j].intensity);
    put_u16(b, at + 2, readings[j].range_mm);
    // bytes at + 4, at + 5: reserved, left 0
  }
  put_u16(b, kChecksumOffset, packet_checksum(std::span(b).first(kChecksumOffset)));
  return b;
}

PacketBytes encode_packet(int index, std::uint16_t speed,
                          const std::array<Reading, kReadingsPerPacket>& readings) {
  std::array<RawReading, kReadingsPerPacket> raw;
  for (std::size_t j = 0; j < readings.size(); ++j) raw[j] = to_raw(readings[j]);
  return encode_packet(index, speed, raw);
}

std::optional<Packet> decode_packet(std::span<const std::uint8_t> bytes, PacketFault* fault) {
  const auto refuse = [fault](PacketFault why) -> std::optional<Packet> {
    if (fault) *fault = why;
    return std::nullopt;
  };
  if (bytes.size() != kPacketSize || bytes[0] != kSync) return refuse(PacketFault::kSync);
  if (bytes[1] < kIndexBase || bytes[1] >= kIndexBase + kPacketsPerRevolution) {
    return refuse(PacketFault::kIndex);
  }
  Packet p;
  p.index = bytes[1] - kIndexBase;
  p.speed = u16(bytes, 2);
  if (!(p.rpm() >= kMinRpm && p.rpm() <= kMaxRpm)) return refuse(PacketFault::kSpeed);
  for (std::size_t j = 0; j < p.readings.size(); ++j) {
    const std::size_t at = kReadingsOffset + j * kReadingSize;
    p.readings[j].intensity = u16(bytes, at);
    p.readings[j].range_mm = u16(bytes, at + 2);
    if (p.readings[j].range_mm > kMaxPlausibleRangeMm) return refuse(PacketFault::kRange);
  }
  if (fault) *fault = PacketFault::kNone;
  return p;
}

}  // namespace lds01

using namespace lds01;

Lds01Decoder::Lds01Decoder(Lds01DecoderOptions options) : options_(options) {}

std::optional<std::size_t> Lds01Decoder::inner_sync(std::size_t at, int index) const {
  const auto same = static_cast<std::uint8_t>(kIndexBase + index);
  const auto next = static_cast<std::uint8_t>(kIndexBase + (index + 1) % kPacketsPerRevolution);
  // j = 41 needs the byte after the candidate (the caller waits for it when byte 41 is a
  // sync): a packet cut by one byte has the next one's sync as its last.
  for (std::size_t j = 2; j < kPacketSize && at + j + 1 < buffer_.size(); ++j) {
    if (buffer_[at + j] != kSync) continue;
    if (buffer_[at + j + 1] == next || buffer_[at + j + 1] == same) return j;
  }
  return std::nullopt;
}

std::vector<Revolution> Lds01Decoder::feed(std::span<const std::uint8_t> bytes, double arrival) {
  std::vector<Revolution> out;
  stats_.bytes_in += bytes.size();
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::size_t pos = 0;
  const auto skip = [&](std::size_t n) {
    pos += n;
    stats_.bytes_skipped += n;
  };
  for (;;) {
    const std::size_t sync =
        std::find(buffer_.begin() + static_cast<std::ptrdiff_t>(pos), buffer_.end(), kSync) -
        buffer_.begin();
    skip(sync - pos);
    const std::size_t left = buffer_.size() - pos;
    if (left < 2) break;
    const std::uint8_t index_byte = buffer_[pos + 1];
    if (index_byte < kIndexBase || index_byte >= kIndexBase + kPacketsPerRevolution) {
      skip(1);  // a 0xFA in garbage or data: not a packet's start
      continue;
    }
    if (left < kPacketSize) break;
    if (buffer_[pos + kPacketSize - 1] == kSync && left == kPacketSize) break;  // see inner_sync
    const int index = index_byte - kIndexBase;
    if (const auto cut = inner_sync(pos, index)) {
      // The next packet's sync and index inside this one: this one was cut short.
      ++stats_.packets_rejected;
      skip(*cut);
      continue;
    }
    const auto packet = decode_packet(std::span(buffer_).subspan(pos, kPacketSize));
    if (!packet) {
      ++stats_.packets_rejected;
      skip(1);  // resync from the next byte: a real packet may start inside this one
      continue;
    }
    // Its last byte came before the bytes after it, at most at the line's rate.
    const std::size_t after = buffer_.size() - pos - kPacketSize;
    const double end_time = arrival - static_cast<double>(after) * kByteTime;
    ++stats_.packets;
    pos += kPacketSize;
    accept(*packet, end_time, out);
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
  return out;
}

void Lds01Decoder::accept(const Packet& packet, double end_time, std::vector<Revolution>& out) {
  const int k = packet.index;
  const double period = 60.0 / packet.rpm();
  auto& a = assembly_;
  if (a.count > 0) {
    // A packet far later than its index says belongs to a later revolution, whatever its
    // index (an outage of about a revolution).
    const int ahead = std::max(k - a.last_index, 0);
    const bool late = end_time - a.last_end > ahead * period / kPacketsPerRevolution + period / 2;
    if (!late && k == a.last_index) {
      ++stats_.packets_duplicate;
      return;
    }
    if (late || k < a.last_index) finish(out);
  }
  a.received[k] = true;
  if (a.count == 0) a.start_estimate = std::numeric_limits<double>::infinity();
  ++a.count;
  a.last_index = k;
  a.last_end = end_time;
  a.speed_sum += packet.speed;
  for (int j = 0; j < kReadingsPerPacket; ++j) {
    auto& r = a.revolution.readings[static_cast<std::size_t>(k * kReadingsPerPacket + j)];
    r.range = packet.readings[static_cast<std::size_t>(j)].range_mm / 1000.0;
    r.intensity = packet.readings[static_cast<std::size_t>(j)].intensity;
  }
  const int last_reading = k * kReadingsPerPacket + kReadingsPerPacket - 1;
  const double estimate = end_time - kPacketTransferTime -
                          last_reading * period / static_cast<double>(kReadingsPerRevolution);
  a.start_estimate = std::min(a.start_estimate, estimate);
  if (k == kPacketsPerRevolution - 1) finish(out);
}

void Lds01Decoder::finish(std::vector<Revolution>& out) {
  auto& a = assembly_;
  if (a.count == 0) return;
  const int missing = kPacketsPerRevolution - a.count;
  if (missing > options_.max_missing_packets) {
    ++stats_.revolutions_cut;
  } else {
    Revolution& r = a.revolution;
    r.rpm = static_cast<double>(a.speed_sum) / (10.0 * a.count);
    r.period = 60.0 / r.rpm;
    r.start_time = a.start_estimate;
    r.missing_packets = missing;
    ++stats_.revolutions;
    stats_.packets_missing += static_cast<std::uint64_t>(missing);
    out.push_back(r);
  }
  a = Assembly{};
}

void Lds01Decoder::reset() {
  stats_.bytes_skipped += buffer_.size();
  buffer_.clear();
  if (assembly_.count > 0) ++stats_.revolutions_cut;
  assembly_ = Assembly{};
}

}  // namespace duo::localizer
