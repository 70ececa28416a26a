// Every golden vector is a test: it parses whole, its CRC holds, it re-encodes byte for byte,
// and the builder for the instruction it shows produces exactly it.

#include <gtest/gtest.h>

#include <functional>

#include "duo/hardware_bridge/crc.hpp"
#include "duo/hardware_bridge/packet_parser.hpp"
#include "golden_vectors.hpp"

namespace duo::hardware_bridge {
namespace {

using test::golden;
using test::load_golden_vectors;

const StatusError kOk{};
const StatusError kAlert{true, ErrorCode::kNone};

Bytes u16le(int v) { return le_bytes(static_cast<std::uint32_t>(v), 2); }
Bytes u32le(int v) { return le_bytes(static_cast<std::uint32_t>(v), 4); }
Bytes hex(const char* s) { return from_hex(s); }

// What our builders make for each vector.
const std::map<std::string, std::function<Bytes()>>& builders() {
  static const std::map<std::string, std::function<Bytes()>> b = {
      {"EM_ping_id1_inst", [] { return make_ping(1); }},
      {"EM_ping_id1_status", [] { return make_status(1, kOk, hex("06 04 26")); }},
      {"EM_ping_bcast_inst", [] { return make_ping(kBroadcastId); }},
      {"EM_ping_id2_status", [] { return make_status(2, kOk, hex("06 04 26")); }},
      {"EM_read_pos_id1_inst", [] { return make_read(1, 132, 4); }},
      {"EM_read_pos_id1_status", [] { return make_status(1, kOk, u32le(166)); }},
      {"EM_write_goalpos_inst", [] { return make_write(1, 116, u32le(512)); }},
      {"EM_write_ack_status", [] { return make_status(1, kOk, {}); }},
      {"EM_reboot_id1_inst", [] { return make_reboot(1); }},
      {"EM_syncread_inst", [] { return make_sync_read(132, 4, hex("01 02")); }},
      {"EM_syncread_id2_status", [] { return make_status(2, kOk, u32le(0x081F)); }},
      {"EM_syncwrite_inst",
       [] {
         const SyncWriteItem items[] = {{1, u32le(150)}, {2, u32le(170)}};
         return make_sync_write(116, 4, items);
       }},
      {"EM_fastsyncread_inst", [] { return make_fast_sync_read(132, 4, hex("03 07 04")); }},
      {"EM_fastsyncread_status",
       [] {
         const FastSyncEntry e[] = {
             {3, kOk, u32le(166)}, {7, kOk, u32le(0x081F)}, {4, kOk, u32le(0x03FF)}};
         return make_fast_sync_status(4, e);
       }},
      {"EM_bulkread_inst",
       [] {
         const BulkReadItem items[] = {{1, 144, 2}, {2, 146, 1}};
         return make_bulk_read(items);
       }},
      {"SDK_syncwrite_goalcur_p100_m100",
       [] {
         const SyncWriteItem items[] = {{1, u16le(100)}, {2, u16le(-100)}};
         return make_sync_write(102, 2, items);
       }},
      {"CALC_syncwrite_goalcur_zero",
       [] {
         const SyncWriteItem items[] = {{1, u16le(0)}, {2, u16le(0)}};
         return make_sync_write(102, 2, items);
       }},
      {"SDK_fastsyncread_126x10_ids12", [] { return make_fast_sync_read(126, 10, hex("01 02")); }},
      {"CALC_fastsyncread_126x10_status",
       [] {
         const FastSyncEntry e[] = {{1, kOk, hex("FB FF 64 00 00 00 01 08 00 00")},
                                    {2, kOk, hex("07 00 C8 00 00 00 02 08 00 00")}};
         return make_fast_sync_status(10, e);
       }},
      {"CALC_syncread_126x10_ids12", [] { return make_sync_read(126, 10, hex("01 02")); }},
      {"CALC_status_id1_126x10",
       [] { return make_status(1, kOk, hex("FB FF 64 00 00 00 01 08 00 00")); }},
      {"CALC_status_id2_126x10",
       [] { return make_status(2, kOk, hex("07 00 C8 00 00 00 02 08 00 00")); }},
      {"SDK_read_126x10_id1", [] { return make_read(1, 126, 10); }},
      {"SDK_write_torque_off_id1", [] { return make_write(1, 64, hex("00")); }},
      {"SDK_write_opmode0_id1", [] { return make_write(1, 11, hex("00")); }},
      {"SDK_write_rdt0_id1", [] { return make_write(1, 9, hex("00")); }},
      {"SDK_write_torque_on_id1", [] { return make_write(1, 64, hex("01")); }},
      {"SDK_write_stuffed_126_FFFFFD000000",
       [] { return make_write(1, 126, hex("FF FF FD 00 00 00")); }},
      {"CALC_status_stuffed_126x10",
       [] { return make_status(1, kOk, hex("FF FF FD 00 00 00 01 08 00 00")); }},
      {"SDK_syncwrite_stuffed_goalpos",
       [] {
         const SyncWriteItem items[] = {{1, hex("FF FF FD 00")}, {2, u32le(0x0800)}};
         return make_sync_write(116, 4, items);
       }},
      {"CALC_read_hwerr_id1", [] { return make_read(1, 70, 1); }},
      {"CALC_status_alert_hwerr_overload", [] { return make_status(1, kAlert, hex("20")); }},
      {"CALC_status_alert_write_ack", [] { return make_status(1, kAlert, {}); }},
  };
  return b;
}

class GoldenVector : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenVector, CrcHolds) {
  const Bytes& v = golden(GetParam());
  ASSERT_GE(v.size(), 10u);
  const std::uint16_t crc = crc16(std::span(v.data(), v.size() - 2));
  EXPECT_EQ(crc & 0xFF, v[v.size() - 2]);
  EXPECT_EQ(crc >> 8, v[v.size() - 1]);
}

TEST_P(GoldenVector, ParsesAsOneWholePacket) {
  const Bytes& v = golden(GetParam());
  PacketParser parser;
  parser.feed(v);
  const auto packet = parser.next();
  ASSERT_TRUE(packet.has_value());
  EXPECT_EQ(packet->wire, v);
  EXPECT_EQ(packet->id, v[4]);
  EXPECT_EQ(static_cast<std::uint8_t>(packet->instruction), v[7]);
  EXPECT_FALSE(parser.next().has_value());
  EXPECT_EQ(parser.buffered(), 0u);
  EXPECT_EQ(parser.stats().crc_errors, 0u);
}

TEST_P(GoldenVector, ReencodesByteForByte) {
  const Bytes& v = golden(GetParam());
  PacketParser parser;
  parser.feed(v);
  const auto packet = parser.next();
  ASSERT_TRUE(packet.has_value());
  if (packet->id == kBroadcastId && packet->instruction == Instruction::kStatus) {
    // A Fast Sync Read reply: split into servos, rebuild. Its data length follows from LEN
    // and the servo count; try the lengths the vectors use.
    bool rebuilt = false;
    for (std::uint16_t length : {4, 10}) {
      const auto entries = decode_fast_sync_status(*packet, length);
      if (!entries) continue;
      EXPECT_EQ(make_fast_sync_status(length, *entries), v);
      rebuilt = true;
    }
    EXPECT_TRUE(rebuilt);
  } else {
    EXPECT_EQ(make_packet(packet->id, packet->instruction, packet->params), v);
  }
}

TEST_P(GoldenVector, OurBuilderMakesIt) {
  const auto it = builders().find(GetParam());
  ASSERT_NE(it, builders().end()) << "no builder expectation for " << GetParam();
  EXPECT_EQ(to_hex(it->second()), to_hex(golden(GetParam())));
}

std::vector<std::string> vector_names() {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : load_golden_vectors()) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Shared, GoldenVector, ::testing::ValuesIn(vector_names()),
                         [](const auto& info) { return info.param; });

TEST(GoldenVectors, FileHoldsEveryVectorWeExpect) {
  const auto vectors = load_golden_vectors();
  EXPECT_EQ(vectors.size(), builders().size());
}

TEST(GoldenVectors, StuffedWriteDecodesToTheUnstuffedData) {
  PacketParser parser;
  parser.feed(golden("SDK_write_stuffed_126_FFFFFD000000"));
  const auto packet = parser.next();
  ASSERT_TRUE(packet);
  EXPECT_EQ(to_hex(packet->params), "7E 00 FF FF FD 00 00 00");
}

TEST(GoldenVectors, FastSyncReplyDecodesToEachServo) {
  PacketParser parser;
  parser.feed(golden("CALC_fastsyncread_126x10_status"));
  const auto packet = parser.next();
  ASSERT_TRUE(packet);
  const auto entries = decode_fast_sync_status(*packet, 10);
  ASSERT_TRUE(entries);
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].id, 1);
  EXPECT_EQ(le_signed(std::span((*entries)[0].data).subspan(0, 2)), -5);
  EXPECT_EQ(le_signed(std::span((*entries)[0].data).subspan(2, 4)), 100);
  EXPECT_EQ(le_signed(std::span((*entries)[0].data).subspan(6, 4)), 0x0801);
  EXPECT_EQ((*entries)[1].id, 2);
  EXPECT_EQ(le_signed(std::span((*entries)[1].data).subspan(0, 2)), 7);
}

TEST(GoldenVectors, AlertStatusCarriesTheAlertBitAndNoErrorCode) {
  PacketParser parser;
  parser.feed(golden("CALC_status_alert_hwerr_overload"));
  const auto status = decode_status(*parser.next());
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->error.alert);
  EXPECT_EQ(status->error.code, ErrorCode::kNone);
  EXPECT_EQ(status->data, Bytes{0x20});
}

}  // namespace
}  // namespace duo::hardware_bridge
