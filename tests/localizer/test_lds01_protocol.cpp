// The LDS-01 byte protocol: the encoder against the notes' layout, and the decoder on good
// revolutions, garbage, wrong and repeated indices, cut packets, zero and impossible values,
// gaps, chunking, and the start-time estimate.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "duo/localizer/lds01_protocol.hpp"
#include "lds01_stream.hpp"

namespace duo::localizer {
namespace {

using namespace lds01;
using test::append;
using test::distinct_readings;
using test::packet_of;
using test::revolution_bytes;

using Readings = std::array<Reading, kReadingsPerRevolution>;

void expect_readings(const Revolution& r, const Readings& want) {
  for (int i = 0; i < kReadingsPerRevolution; ++i) {
    const auto& got = r.readings[static_cast<std::size_t>(i)];
    const auto& w = want[static_cast<std::size_t>(i)];
    ASSERT_NEAR(got.range, std::round(w.range * 1000) / 1000, 1e-12) << "reading " << i;
    ASSERT_EQ(got.intensity, w.intensity) << "reading " << i;
  }
}

TEST(Lds01Packet, BytesAreTheNotesLayout) {
  const std::array<RawReading, 6> six{
      {{0x0102, 0x0304}, {0x1112, 0x0D14}, {0, 0}, {0xFFFF, 120}, {7, 3500}, {0x2122, 0x0001}}};
  const PacketBytes b = encode_packet(17, 0x0BB8, six);  // 300.0 rpm
  EXPECT_EQ(b[0], 0xFA);
  EXPECT_EQ(b[1], 0xA0 + 17);
  EXPECT_EQ(b[2], 0xB8);  // speed, little-endian
  EXPECT_EQ(b[3], 0x0B);
  // Reading j at 4 + 6j: intensity LE, range mm LE, two reserved bytes.
  EXPECT_EQ(b[4], 0x02);
  EXPECT_EQ(b[5], 0x01);
  EXPECT_EQ(b[6], 0x04);
  EXPECT_EQ(b[7], 0x03);
  EXPECT_EQ(b[8], 0);
  EXPECT_EQ(b[9], 0);
  EXPECT_EQ(b[10], 0x12);
  EXPECT_EQ(b[13], 0x0D);
  EXPECT_EQ(b[4 + 6 * 5], 0x22);
  EXPECT_EQ(b[4 + 6 * 5 + 2], 0x01);
  unsigned sum = 0;
  for (int i = 0; i < 40; ++i) sum += b[static_cast<std::size_t>(i)];
  EXPECT_EQ(b[40], sum & 0xFF);  // our checksum rule: the byte sum, LE
  EXPECT_EQ(b[41], (sum >> 8) & 0xFF);
  const auto p = decode_packet(b);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->index, 17);
  EXPECT_DOUBLE_EQ(p->rpm(), 300.0);
  EXPECT_EQ(p->readings, six);
  EXPECT_THROW(encode_packet(60, 3000, six), std::invalid_argument);
}

TEST(Lds01Packet, MetresBecomeMillimetres) {
  EXPECT_EQ(to_raw(Reading{1.2345, 9}).range_mm, 1235);  // rounded (1234.5 -> 1235)
  EXPECT_EQ(to_raw(Reading{0.0, 9}).range_mm, 0);
  EXPECT_EQ(to_raw(Reading{-1.0, 9}).range_mm, 0);
  EXPECT_EQ(to_raw(Reading{std::nan(""), 9}).range_mm, 0);
  EXPECT_EQ(to_raw(Reading{100.0, 9}).range_mm, 65535);
  EXPECT_EQ(to_raw(Reading{1.0, 9}).intensity, 9);
}

TEST(Lds01Packet, ImpossibleValuesAreRefused) {
  std::array<RawReading, 6> six{};
  PacketFault why{};
  EXPECT_FALSE(decode_packet(encode_packet(3, 0, six), &why));  // motor stopped
  EXPECT_EQ(why, PacketFault::kSpeed);
  EXPECT_FALSE(decode_packet(encode_packet(3, 60000, six), &why));  // 6000 rpm
  EXPECT_EQ(why, PacketFault::kSpeed);
  six[4].range_mm = 20000;  // 20 m: beyond anything the sensor measures
  EXPECT_FALSE(decode_packet(encode_packet(3, 3000, six), &why));
  EXPECT_EQ(why, PacketFault::kRange);
  six[4].range_mm = kMaxPlausibleRangeMm;
  EXPECT_TRUE(decode_packet(encode_packet(3, 3000, six), &why));
  auto bytes = encode_packet(3, 3000, six);
  bytes[1] = 0xA0 + 60;
  EXPECT_FALSE(decode_packet(bytes, &why));
  EXPECT_EQ(why, PacketFault::kIndex);
}

TEST(Lds01Decoder, AGoodRevolution) {
  const Readings in = distinct_readings();
  Lds01Decoder d;
  const auto bytes = revolution_bytes(in, 3012);  // 301.2 rpm
  const auto out = d.feed(bytes, 100.0);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
  EXPECT_DOUBLE_EQ(out[0].rpm, 301.2);
  EXPECT_DOUBLE_EQ(out[0].period, 60.0 / 301.2);
  EXPECT_EQ(out[0].missing_packets, 0);
  const auto& s = d.stats();
  EXPECT_EQ(s.bytes_in, 2520u);
  EXPECT_EQ(s.packets, 60u);
  EXPECT_EQ(s.bytes_skipped, 0u);
  EXPECT_EQ(s.packets_rejected, 0u);
  EXPECT_EQ(s.revolutions, 1u);
  EXPECT_EQ(s.revolutions_cut, 0u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(Lds01Decoder, PacketKReadingJIsReading6kPlusJ) {
  // Only packet 33's reading 2 has a return: it is reading 200 of the revolution.
  Readings in{};
  in[200] = Reading{1.5, 77};
  Lds01Decoder d;
  const auto out = d.feed(revolution_bytes(in), 0.0);
  ASSERT_EQ(out.size(), 1u);
  for (int i = 0; i < kReadingsPerRevolution; ++i) {
    EXPECT_EQ(out[0].readings[static_cast<std::size_t>(i)].range, i == 200 ? 1.5 : 0.0) << i;
  }
  EXPECT_EQ(out[0].readings[200].intensity, 77);
}

TEST(Lds01Decoder, GarbageBetweenPacketsIsSkipped) {
  const Readings in = distinct_readings();
  std::vector<std::uint8_t> bytes;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 30);
  std::size_t garbage = 0;
  for (int k = 0; k < kPacketsPerRevolution; ++k) {
    const int n = length(rng);
    for (int i = 0; i < n; ++i) {
      // Garbage without a sync byte, and now and then a sync with an index that is none.
      auto b = static_cast<std::uint8_t>(byte(rng));
      if (b == kSync) b = 0x00;
      bytes.push_back(b);
    }
    garbage += static_cast<std::size_t>(n);
    if (k % 7 == 0) {
      bytes.insert(bytes.end(), {kSync, 0x42, kSync, 0xFF, kSync});  // false syncs
      garbage += 5;
    }
    append(bytes, packet_of(in, k));
  }
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
  EXPECT_EQ(out[0].missing_packets, 0);
  EXPECT_EQ(d.stats().bytes_skipped, garbage);
  EXPECT_EQ(d.stats().packets, 60u);
}

TEST(Lds01Decoder, AFalseSyncWithTheNextIndexDoesNotSwallowThePacket) {
  // Garbage ending in 0xFA 0xA5, then the real packet 5: the candidate holds packet 5's own
  // sync and index, so it is taken for what it is, a false start.
  const Readings in = distinct_readings();
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 5; ++k) append(bytes, packet_of(in, k));
  bytes.insert(bytes.end(), {0x13, kSync, 0xA5, 0x10, 0x27});
  for (int k = 5; k < 60; ++k) append(bytes, packet_of(in, k));
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_packets, 0);
  expect_readings(out[0], in);
  EXPECT_EQ(d.stats().packets_rejected, 1u);
  EXPECT_EQ(d.stats().bytes_skipped, 5u);
}

TEST(Lds01Decoder, AWrongIndexLosesOnlyThatPacket) {
  const Readings in = distinct_readings();
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 60; ++k) {
    auto p = packet_of(in, k);
    if (k == 12) p[1] = 0xA0 + 60;  // beyond 59
    if (k == 40) p[1] = 0x9F;       // below 0xA0
    append(bytes, p);
  }
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_packets, 2);
  for (int i = 0; i < kReadingsPerRevolution; ++i) {
    const bool lost = i / 6 == 12 || i / 6 == 40;
    EXPECT_EQ(out[0].readings[static_cast<std::size_t>(i)].range,
              lost ? 0.0 : std::round(in[static_cast<std::size_t>(i)].range * 1000) / 1000)
        << i;
  }
  EXPECT_EQ(d.stats().bytes_skipped, 2 * kPacketSize);
  EXPECT_EQ(d.stats().packets_missing, 2u);
}

TEST(Lds01Decoder, ARepeatedIndexIsADuplicate) {
  const Readings in = distinct_readings();
  const Readings other = distinct_readings(5);
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 60; ++k) {
    append(bytes, packet_of(in, k));
    if (k == 30) append(bytes, packet_of(other, k));  // packet 30 again: dropped
  }
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
  EXPECT_EQ(d.stats().packets_duplicate, 1u);
  EXPECT_EQ(d.stats().packets, 61u);
}

TEST(Lds01Decoder, AnIndexGoingBackStartsTheNextRevolution) {
  const Readings first = distinct_readings(1);
  const Readings second = distinct_readings(2);
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 55; ++k) append(bytes, packet_of(first, k));  // 55..59 never came
  const auto rest = revolution_bytes(second);
  bytes.insert(bytes.end(), rest.begin(), rest.end());
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].missing_packets, 5);
  EXPECT_EQ(out[0].readings[330].range, 0.0);  // packet 55
  EXPECT_NEAR(out[0].readings[329].range, first[329].range, 1e-3);
  EXPECT_EQ(out[1].missing_packets, 0);
  expect_readings(out[1], second);
}

TEST(Lds01Decoder, ACutPacketIsDroppedAndTheNextOneKept) {
  const Readings in = distinct_readings();
  for (const std::size_t kept : {2u, 17u, 30u, 41u}) {
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 60; ++k) {
      const auto p = packet_of(in, k);
      bytes.insert(bytes.end(), p.begin(), p.begin() + (k == 20 ? kept : kPacketSize));
    }
    Lds01Decoder d;
    const auto out = d.feed(bytes, 0.0);
    ASSERT_EQ(out.size(), 1u) << kept;
    EXPECT_EQ(out[0].missing_packets, 1) << kept;
    EXPECT_EQ(out[0].readings[120].range, 0.0) << kept;  // packet 20's first reading
    EXPECT_NEAR(out[0].readings[126].range, in[126].range, 1e-3) << kept;  // packet 21's
    EXPECT_EQ(d.stats().bytes_skipped, kept) << kept;
    EXPECT_EQ(d.stats().packets, 59u) << kept;
  }
}

TEST(Lds01Decoder, ACutPacketAtTheEndWaitsThenResyncs) {
  // The cut packet is the last thing received: the decoder holds it, and the next bytes (a
  // whole revolution) show it was cut.
  const Readings in = distinct_readings();
  const auto p = packet_of(in, 59);
  std::vector<std::uint8_t> cut(p.begin(), p.begin() + 25);
  Lds01Decoder d;
  EXPECT_TRUE(d.feed(cut, 0.0).empty());
  EXPECT_EQ(d.buffered(), 25u);
  const auto out = d.feed(revolution_bytes(in), 0.1);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
  EXPECT_EQ(d.stats().bytes_skipped, 25u);
}

TEST(Lds01Decoder, APacketEndingInASyncByteWaitsForTheNextByte) {
  // Its checksum's high byte is 0xFA (the scanner's rule is unknown: it may be): it is whole
  // when the next packet's sync follows, cut when the next packet's index does.
  const Readings in = distinct_readings();
  auto p = packet_of(in, 59);
  p[41] = kSync;
  Lds01Decoder d;
  std::vector<std::uint8_t> first;
  for (int k = 0; k < 59; ++k) append(first, packet_of(in, k));
  append(first, p);
  EXPECT_TRUE(d.feed(first, 0.0).empty());
  EXPECT_EQ(d.buffered(), kPacketSize);  // held for one more byte
  const std::uint8_t next_sync[] = {kSync};
  const auto out = d.feed(next_sync, 0.001);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
  EXPECT_EQ(d.stats().packets_rejected, 0u);
}

TEST(Lds01Decoder, ZeroAndOutOfRangeRangesAreKeptAsSent) {
  Readings in = distinct_readings();
  in[0].range = 0.0;   // no return
  in[1].range = 0.05;  // nearer than the sensor measures
  in[2].range = 3.9;   // farther than it is specified for
  in[3].range = 0.12;  // the limits themselves
  in[4].range = 3.5;
  Lds01Decoder d;
  const auto out = d.feed(revolution_bytes(in), 0.0);
  ASSERT_EQ(out.size(), 1u);
  const auto& r = out[0].readings;
  EXPECT_EQ(r[0].range, 0.0);
  EXPECT_DOUBLE_EQ(r[1].range, 0.05);
  EXPECT_DOUBLE_EQ(r[2].range, 3.9);
  EXPECT_FALSE(Revolution::valid(r[0].range));
  EXPECT_FALSE(Revolution::valid(r[1].range));
  EXPECT_FALSE(Revolution::valid(r[2].range));
  EXPECT_TRUE(Revolution::valid(r[3].range));
  EXPECT_TRUE(Revolution::valid(r[4].range));
  Readings none{};  // a revolution of no returns at all is still a revolution
  const auto empty = d.feed(revolution_bytes(none), 1.0);
  ASSERT_EQ(empty.size(), 1u);
  for (const auto& reading : empty[0].readings) EXPECT_EQ(reading.range, 0.0);
}

TEST(Lds01Decoder, PacketsWithImpossibleValuesAreRejected) {
  const Readings in = distinct_readings();
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 60; ++k) {
    if (k == 8) {
      append(bytes, packet_of(in, k, 0));  // rpm 0
    } else if (k == 9) {
      append(bytes, packet_of(in, k, 50000));  // 5000 rpm
    } else if (k == 10) {
      Readings far = in;
      far[61].range = 30.0;  // 30 m
      append(bytes, packet_of(far, k));
    } else {
      append(bytes, packet_of(in, k));
    }
  }
  Lds01Decoder d;
  const auto out = d.feed(bytes, 0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_packets, 3);
  EXPECT_DOUBLE_EQ(out[0].rpm, 300.0);  // the refused speeds are in no mean
  EXPECT_EQ(d.stats().packets_rejected, 3u);
  EXPECT_EQ(d.stats().bytes_skipped, 3 * kPacketSize);
}

TEST(Lds01Decoder, GapsAreCountedAndTooManyCutTheRevolution) {
  const Readings in = distinct_readings();
  const auto with_gap = [&](int from, int count) {
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 60; ++k) {
      if (k < from || k >= from + count) append(bytes, packet_of(in, k));
    }
    return bytes;
  };
  Lds01Decoder d;  // at most 10 missing
  auto out = d.feed(with_gap(10, 10), 0.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_packets, 10);
  for (int i = 60; i < 120; ++i) EXPECT_EQ(out[0].readings[static_cast<std::size_t>(i)].range, 0.0);
  EXPECT_NEAR(out[0].readings[120].range, in[120].range, 1e-3);
  out = d.feed(with_gap(10, 11), 1.0);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(d.stats().revolutions_cut, 1u);
  EXPECT_EQ(d.stats().packets_missing, 10u);
  // Joining the stream halfway: the first, partial revolution is cut, the next one whole.
  Lds01Decoder joined;
  auto half = with_gap(0, 30);
  const auto whole = revolution_bytes(in);
  half.insert(half.end(), whole.begin(), whole.end());
  out = joined.feed(half, 2.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_packets, 0);
  EXPECT_EQ(joined.stats().revolutions_cut, 1u);
}

//! A stream of `revolutions` at line timing: packet k of revolution n ends at
//! t0 + n T + (6k + 5) T / 360 + the packet's transfer time, its bytes evenly before.
struct TimedStream {
  std::vector<std::uint8_t> bytes;
  std::vector<double> byte_end;  // when each byte's last bit was on the line [s]
  double t0{1000.0};
  double period{0.2};
};

TimedStream timed_stream(int revolutions, std::uint16_t speed = 3000) {
  TimedStream s;
  s.period = 600.0 / speed;
  for (int n = 0; n < revolutions; ++n) {
    const Readings in = distinct_readings(n);
    for (int k = 0; k < 60; ++k) {
      const auto p = packet_of(in, k, speed);
      const double end = s.t0 + n * s.period + (6 * k + 5) * s.period / 360 + kPacketTransferTime;
      for (std::size_t b = 0; b < kPacketSize; ++b) {
        s.bytes.push_back(p[b]);
        s.byte_end.push_back(end - static_cast<double>(kPacketSize - 1 - b) * kByteTime);
      }
    }
  }
  return s;
}

TEST(Lds01Decoder, EveryChunkingGivesTheSameRevolutions) {
  // Each chunk is handed over when its last byte is there: the estimate is then exact.
  const TimedStream s = timed_stream(3);
  std::vector<Revolution> reference;
  Lds01DecoderStats reference_stats;
  for (std::size_t chunk = 1; chunk <= 100; ++chunk) {
    Lds01Decoder d;
    std::vector<Revolution> out;
    for (std::size_t at = 0; at < s.bytes.size(); at += chunk) {
      const std::size_t n = std::min(chunk, s.bytes.size() - at);
      auto got = d.feed(std::span(s.bytes).subspan(at, n), s.byte_end[at + n - 1]);
      out.insert(out.end(), got.begin(), got.end());
    }
    ASSERT_EQ(out.size(), 3u) << "chunks of " << chunk;
    for (std::size_t n = 0; n < out.size(); ++n) {
      // A chunk that ends at a packet's end makes that packet's estimate exact (1 byte,
      // 42 bytes); otherwise the idle line between packets inside a chunk makes each
      // estimate late by at most that idle time (T/60 - transfer).
      const double truth = s.t0 + static_cast<double>(n) * s.period;
      const double late = chunk == 1 || chunk == kPacketSize ? 1e-9 : s.period / 60;
      EXPECT_GE(out[n].start_time, truth - 1e-9) << "chunks of " << chunk << ", revolution " << n;
      EXPECT_LE(out[n].start_time, truth + late) << "chunks of " << chunk << ", revolution " << n;
      expect_readings(out[n], distinct_readings(static_cast<int>(n)));
    }
    if (chunk == 1) {
      reference = out;
      reference_stats = d.stats();
      continue;
    }
    for (std::size_t n = 0; n < out.size(); ++n) {
      EXPECT_EQ(out[n].rpm, reference[n].rpm);
      EXPECT_EQ(out[n].missing_packets, reference[n].missing_packets);
    }
    EXPECT_EQ(d.stats().packets, reference_stats.packets);
    EXPECT_EQ(d.stats().bytes_skipped, reference_stats.bytes_skipped);
    EXPECT_EQ(d.stats().revolutions, reference_stats.revolutions);
  }
}

TEST(Lds01Decoder, StartTimeIsTheEarliestEstimateUnderLateArrivals) {
  // Each packet handed over late by 1..6 ms (USB latency, a busy host), one of them on time:
  // start_time is exact. All of them late by at least 1 ms: at most that much late.
  const TimedStream s = timed_stream(1, 2950);  // 295 rpm
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> latency(0.001, 0.006);
  for (const bool one_on_time : {true, false}) {
    Lds01Decoder d;
    std::vector<Revolution> out;
    for (int k = 0; k < 60; ++k) {
      const std::size_t end = static_cast<std::size_t>(k + 1) * kPacketSize;
      const double late = one_on_time && k == 37 ? 0.0 : latency(rng);
      auto got = d.feed(std::span(s.bytes).subspan(end - kPacketSize, kPacketSize),
                        s.byte_end[end - 1] + late);
      out.insert(out.end(), got.begin(), got.end());
    }
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].period, 60.0 / 295.0, 1e-12);
    if (one_on_time) {
      EXPECT_NEAR(out[0].start_time, s.t0, 1e-9);
    } else {
      EXPECT_GE(out[0].start_time, s.t0 + 0.001 - 1e-9);
      EXPECT_LE(out[0].start_time, s.t0 + 0.006);
    }
    EXPECT_NEAR(out[0].end_time(), s.t0 + 359 * out[0].period / 360 + (out[0].start_time - s.t0),
                1e-9);
  }
}

TEST(Lds01Decoder, APacketARevolutionLateBelongsToTheNextOne) {
  // Packets 0..39, an outage, then 45..59 one revolution later: they are a new revolution
  // (though their indices go on upwards), and the first is emitted without its last 20.
  TimedStream s = timed_stream(2);
  Lds01Decoder d(Lds01DecoderOptions{.max_missing_packets = 45});
  std::vector<Revolution> out;
  const auto feed_packet = [&](int n, int k) {
    const std::size_t end = static_cast<std::size_t>(n * 60 + k + 1) * kPacketSize;
    auto got =
        d.feed(std::span(s.bytes).subspan(end - kPacketSize, kPacketSize), s.byte_end[end - 1]);
    out.insert(out.end(), got.begin(), got.end());
  };
  for (int k = 0; k < 40; ++k) feed_packet(0, k);
  for (int k = 45; k < 60; ++k) feed_packet(1, k);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].missing_packets, 20);
  EXPECT_NEAR(out[0].start_time, s.t0, 1e-9);
  EXPECT_EQ(out[1].missing_packets, 45);
  EXPECT_NEAR(out[1].start_time, s.t0 + s.period, 1e-9);
  expect_readings(out[1], [&] {
    Readings want{};
    const Readings second = distinct_readings(1);
    for (int i = 270; i < 360; ++i)
      want[static_cast<std::size_t>(i)] = second[static_cast<std::size_t>(i)];
    return want;
  }());
}

TEST(Lds01Decoder, ResetForgetsTheBytesAndTheRevolutionUnderWay) {
  const Readings in = distinct_readings();
  auto bytes = revolution_bytes(in);
  Lds01Decoder d;
  EXPECT_TRUE(d.feed(std::span(bytes).first(1000), 0.0).empty());
  EXPECT_EQ(d.buffered(), 1000u % kPacketSize);
  d.reset();
  EXPECT_EQ(d.buffered(), 0u);
  EXPECT_EQ(d.stats().revolutions_cut, 1u);
  EXPECT_EQ(d.stats().bytes_skipped, 1000u % kPacketSize);
  const auto out = d.feed(bytes, 1.0);
  ASSERT_EQ(out.size(), 1u);
  expect_readings(out[0], in);
}

TEST(Lds01Decoder, EveryByteIsAccountedFor) {
  // Random splices of packets, garbage and cut packets: every byte fed is in a packet,
  // skipped or buffered, and nothing emitted has more than the allowed gaps.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> what(0, 9), byte(0, 255), cut(1, 41);
  const Readings in = distinct_readings();
  Lds01Decoder d(Lds01DecoderOptions{.max_missing_packets = 30});
  std::vector<std::uint8_t> bytes;
  int k = 0;
  std::size_t revolutions = 0;
  for (int i = 0; i < 5000; ++i) {
    bytes.clear();
    const int w = what(rng);
    const auto p = packet_of(in, k);
    if (w < 7) {
      append(bytes, p);
    } else if (w == 7) {
      bytes.insert(bytes.end(), p.begin(), p.begin() + cut(rng));
    } else {
      for (int j = cut(rng); j > 0; --j) bytes.push_back(static_cast<std::uint8_t>(byte(rng)));
    }
    k = (k + 1) % 60;
    const auto out = d.feed(bytes, i * 0.2 / 60);
    revolutions += out.size();
    for (const auto& r : out) EXPECT_LE(r.missing_packets, 30);
    const auto& s = d.stats();
    ASSERT_EQ(s.bytes_in, s.packets * kPacketSize + s.bytes_skipped + d.buffered());
  }
  EXPECT_EQ(revolutions, d.stats().revolutions);
  EXPECT_GT(d.stats().revolutions, 10u);
}

}  // namespace
}  // namespace duo::localizer
