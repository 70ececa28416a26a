// The streaming parser: split reads, garbage, stray bytes, bad CRCs, bad lengths.

#include <gtest/gtest.h>

#include <random>

#include "duo/hardware_bridge/crc.hpp"
#include "duo/hardware_bridge/packet_parser.hpp"
#include "golden_vectors.hpp"

namespace duo::hardware_bridge {
namespace {

using test::golden;

std::vector<Packet> drain(PacketParser& parser) {
  std::vector<Packet> out;
  while (auto p = parser.next()) out.push_back(std::move(*p));
  return out;
}

TEST(Crc16, MatchesTheCheckValueOfCrc16Buypass) {
  const std::string check = "123456789";
  EXPECT_EQ(crc16(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
            0xFEE8);
}

TEST(Crc16, ContinuesFromAnEarlierValue) {
  const Bytes a = from_hex("FF FF FD 00 01");
  const Bytes b = from_hex("03 00 01");
  Bytes ab = a;
  ab.insert(ab.end(), b.begin(), b.end());
  EXPECT_EQ(crc16(b, crc16(a)), crc16(ab));
}

TEST(Stuffing, StuffsEveryHeaderPatternAlsoInShortRegions) {
  EXPECT_EQ(to_hex(stuff(from_hex("FF FF FD"))), "FF FF FD FD");
  EXPECT_EQ(to_hex(stuff(from_hex("FF FF FF FD 00"))), "FF FF FF FD FD 00");
  EXPECT_EQ(to_hex(stuff(from_hex("FF FF FD FF FF FD"))), "FF FF FD FD FF FF FD FD");
  EXPECT_EQ(to_hex(stuff(from_hex("FF FD FF"))), "FF FD FF");
  EXPECT_EQ(to_hex(stuff(from_hex("FF FF"))), "FF FF");
}

TEST(Stuffing, UnstuffKeepsEveryOtherByte) {
  // The ROBOTIS SDK's unstuffing dropped bytes after a stuffed pattern: ours must not.
  EXPECT_EQ(to_hex(unstuff(from_hex("FF FF FD FD 00 00 00 01 08"))), "FF FF FD 00 00 00 01 08");
  EXPECT_EQ(to_hex(unstuff(from_hex("FF FF FD FD"))), "FF FF FD");
  EXPECT_EQ(to_hex(unstuff(from_hex("FF FF FD"))), "FF FF FD");
  EXPECT_EQ(to_hex(unstuff(from_hex("01 FF FF FD FD FF FF FD FD 02"))), "01 FF FF FD FF FF FD 02");
}

TEST(Stuffing, RoundTripsRandomRegionsRichInFF) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 3);
  const std::uint8_t alphabet[] = {0xFF, 0xFD, 0x00, 0x55};
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes region(static_cast<std::size_t>(rng() % 40));
    for (auto& b : region) b = alphabet[pick(rng)];
    EXPECT_EQ(unstuff(stuff(region)), region) << to_hex(region);
  }
}

TEST(PacketParser, ParsesAPacketFedOneByteAtATime) {
  const Bytes& v = golden("CALC_status_stuffed_126x10");
  PacketParser parser;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    parser.feed(std::span(&v[i], 1));
    EXPECT_FALSE(parser.next().has_value()) << "early packet at byte " << i;
  }
  parser.feed(std::span(&v.back(), 1));
  const auto p = parser.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->wire, v);
}

TEST(PacketParser, SkipsGarbageAndStrayBytesBetweenPackets) {
  Bytes stream = from_hex("00 13 FF FF FF FD 37 FF");
  const Bytes& a = golden("EM_ping_id1_status");
  const Bytes& b = golden("EM_ping_id2_status");
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), {0xFF, 0x00, 0xFD});
  stream.insert(stream.end(), b.begin(), b.end());
  PacketParser parser;
  parser.feed(stream);
  const auto packets = drain(parser);
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0].wire, a);
  EXPECT_EQ(packets[1].wire, b);
  EXPECT_EQ(parser.stats().discarded_bytes, 8u + 3u);
}

TEST(PacketParser, ResynchronisesAfterABadCrc) {
  Bytes bad = golden("EM_read_pos_id1_status");
  bad[9] ^= 0x01;  // a flipped data bit
  const Bytes& good = golden("EM_write_ack_status");
  Bytes stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  PacketParser parser;
  parser.feed(stream);
  const auto packets = drain(parser);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].wire, good);
  EXPECT_EQ(parser.stats().crc_errors, 1u);
}

TEST(PacketParser, AHeaderInsideABadPacketIsFound) {
  // A truncated packet (its tail lost) followed by a whole one: the whole one's header lies
  // inside what the first one's LEN claims, and must still be found.
  const Bytes& v = golden("CALC_status_id1_126x10");
  Bytes stream(v.begin(), v.begin() + 12);
  stream.insert(stream.end(), v.begin(), v.end());
  stream.insert(stream.end(), v.begin(), v.end());
  PacketParser parser;
  parser.feed(stream);
  const auto packets = drain(parser);
  ASSERT_GE(packets.size(), 1u);
  EXPECT_EQ(packets.back().wire, v);
}

TEST(PacketParser, RefusesLengthsOutOfRange) {
  PacketParser parser;
  parser.feed(from_hex("FF FF FD 00 01 02 00 55 00"));  // LEN 2 < 3
  EXPECT_FALSE(parser.next());
  parser.feed(from_hex("FF FF FD 00 01 FF FF"));  // LEN 65535
  EXPECT_FALSE(parser.next());
  EXPECT_EQ(parser.stats().bad_lengths, 2u);
  parser.feed(golden("EM_ping_id1_status"));
  const auto p = parser.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->wire, golden("EM_ping_id1_status"));
}

TEST(PacketParser, WaitsForTheRestOfAPacketAndKeepsAPartialHeader) {
  PacketParser parser;
  parser.feed(from_hex("12 34 FF FF"));
  EXPECT_FALSE(parser.next());
  EXPECT_EQ(parser.buffered(), 2u);  // FF FF may start a header
  parser.feed(from_hex("FD 00 01 03 00 01"));
  EXPECT_FALSE(parser.next());
  parser.feed(from_hex("19 4E"));
  const auto p = parser.next();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->wire, golden("EM_ping_id1_inst"));
}

TEST(PacketParser, EveryVectorInOneStreamWithRandomSplits) {
  std::mt19937 rng(11);
  const auto vectors = test::load_golden_vectors();
  Bytes stream;
  std::vector<Bytes> expected;
  for (const auto& [name, bytes] : vectors) {
    stream.insert(stream.end(), bytes.begin(), bytes.end());
    expected.push_back(bytes);
    for (int junk = static_cast<int>(rng() % 4); junk > 0; --junk) {
      stream.push_back(static_cast<std::uint8_t>(rng() % 0xFD));  // never FF: no fake header
    }
  }
  PacketParser parser;
  std::vector<Packet> got;
  for (std::size_t i = 0; i < stream.size();) {
    const std::size_t n = std::min<std::size_t>(1 + rng() % 17, stream.size() - i);
    parser.feed(std::span(stream.data() + i, n));
    i += n;
    for (auto& p : drain(parser)) got.push_back(std::move(p));
  }
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].wire, expected[i]);
}

TEST(FastSyncStatus, ABadShareCrcIsRefused) {
  Bytes v = golden("EM_fastsyncread_status");
  // Corrupt the first share's CRC and re-seal the packet CRC so the parser accepts it.
  v[15] ^= 0xFF;
  const std::uint16_t crc = crc16(std::span(v.data(), v.size() - 2));
  v[v.size() - 2] = static_cast<std::uint8_t>(crc & 0xFF);
  v[v.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
  PacketParser parser;
  parser.feed(v);
  const auto p = parser.next();
  ASSERT_TRUE(p);
  std::string why;
  EXPECT_FALSE(decode_fast_sync_status(*p, 4, &why));
  EXPECT_NE(why.find("share 0"), std::string::npos) << why;
}

TEST(FastSyncStatus, AWrongDataLengthIsRefused) {
  PacketParser parser;
  parser.feed(golden("EM_fastsyncread_status"));
  const auto p = parser.next();
  ASSERT_TRUE(p);
  EXPECT_FALSE(decode_fast_sync_status(*p, 10));
}

TEST(Builders, SyncWriteRefusesAnItemOfTheWrongLength) {
  const SyncWriteItem items[] = {{1, {0x00}}};
  EXPECT_THROW(make_sync_write(102, 2, items), std::invalid_argument);
}

TEST(ErrorByte, SplitsAlertAndCode) {
  const auto e = StatusError::from_byte(0x84);
  EXPECT_TRUE(e.alert);
  EXPECT_EQ(e.code, ErrorCode::kDataRange);
  EXPECT_EQ(e.to_byte(), 0x84);
  EXPECT_EQ(to_string(ErrorCode::kAccess), "access error");
}

TEST(Hex, RefusesWhatIsNotAByte) {
  EXPECT_THROW(from_hex("FF GG"), std::invalid_argument);
  EXPECT_THROW(from_hex("100"), std::invalid_argument);
}

}  // namespace
}  // namespace duo::hardware_bridge
