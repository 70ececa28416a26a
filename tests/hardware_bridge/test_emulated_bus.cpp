// The emulated bus as a program sees it through the pty: raw Protocol 2.0 exchanges.

#include <gtest/gtest.h>

#include "duo/dynamixel_emulation/emulated_bus.hpp"
#include "duo/hardware_bridge/dynamixel_bus.hpp"
#include "golden_vectors.hpp"

namespace duo::hardware_bridge {
namespace {

namespace x = xm430;
using namespace std::chrono_literals;

struct Line {
  explicit Line(EmulatedBusOptions options = {})
      : emulator(std::move(options)),
        bus(std::make_unique<SerialPort>(emulator.port(), 1'000'000), 20ms) {}
  //! Every packet that arrives within `wait` after sending `packet`.
  std::vector<Packet> ask(const Bytes& packet, std::chrono::milliseconds wait = 30ms) {
    bus.flush();
    bus.send(packet);
    std::vector<Packet> out;
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (auto p = bus.receive(deadline)) out.push_back(std::move(*p));
    return out;
  }
  EmulatedBus emulator;
  DynamixelBus bus;
};

TEST(EmulatedBus, AnswersAPingAsTheManualShows) {
  Line line;
  // The e-manual's servo is model 1030 firmware 38 in its example, ours reports 48.
  const auto replies = line.ask(make_ping(1));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(to_hex(replies[0].wire), to_hex(make_status(1, {}, from_hex("06 04 30"))));
}

TEST(EmulatedBus, BroadcastPingIsAnsweredByEveryServoInIdOrder) {
  Line line;
  const auto replies = line.ask(make_ping(kBroadcastId));
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0].id, 1);
  EXPECT_EQ(replies[1].id, 2);
}

TEST(EmulatedBus, SyncReadRepliesInTheListedOrder) {
  Line line;
  const std::uint8_t ids[] = {2, 1};
  const auto replies = line.ask(make_sync_read(x::kPresentInputVoltage, 2, ids));
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0].id, 2);
  EXPECT_EQ(replies[1].id, 1);
  EXPECT_EQ(decode_status(replies[1])->data, le_bytes(120, 2));
}

TEST(EmulatedBus, FastSyncReadIsOnePacketWithRunningCrcs) {
  Line line;
  const std::uint8_t ids[] = {1, 2};
  const auto replies = line.ask(make_fast_sync_read(x::kPresentCurrent, 10, ids));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].wire.size(), 36u);
  const auto entries = decode_fast_sync_status(replies[0], 10);
  ASSERT_TRUE(entries);
  EXPECT_EQ((*entries)[0].id, 1);
  EXPECT_EQ((*entries)[1].id, 2);
}

TEST(EmulatedBus, AMissingServoBreaksTheFastSyncChain) {
  Line line;
  line.emulator.servo(1).set_responding(false);
  const std::uint8_t ids[] = {1, 2};
  EXPECT_TRUE(line.ask(make_fast_sync_read(x::kPresentCurrent, 10, ids)).empty());
}

TEST(EmulatedBus, BulkReadReadsADifferentFieldFromEachServo) {
  Line line;
  line.emulator.servo(2).set_temperature(44);
  const BulkReadItem items[] = {{1, x::kPresentInputVoltage, 2}, {2, x::kPresentTemperature, 1}};
  const auto replies = line.ask(make_bulk_read(items));
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(decode_status(replies[0])->data, le_bytes(120, 2));
  EXPECT_EQ(decode_status(replies[1])->data, Bytes{44});
}

TEST(EmulatedBus, StatusReturnLevelSilencesWriteAcksButNotPings) {
  Line line;
  // The level applies from the write that sets it (no ack for it either).
  ASSERT_TRUE(line.ask(make_write(1, x::kStatusReturnLevel, Bytes{1})).empty());
  EXPECT_EQ(line.emulator.servo(1).status_return_level(), 1);
  EXPECT_TRUE(line.ask(make_write(1, x::kLed, Bytes{1})).empty());
  EXPECT_EQ(line.emulator.servo(1).table_value(x::kLed, 1), 1);
  EXPECT_EQ(line.ask(make_read(1, x::kLed, 1)).size(), 1u);
  ASSERT_TRUE(line.ask(make_write(1, x::kStatusReturnLevel, Bytes{0})).empty());
  EXPECT_TRUE(line.ask(make_read(1, x::kLed, 1)).empty());
  EXPECT_EQ(line.ask(make_ping(1)).size(), 1u);
}

TEST(EmulatedBus, ReturnDelayIsWaitedOnTheEmulatorClock) {
  auto clock = std::make_shared<ManualEmulatorClock>(std::chrono::seconds(5));
  EmulatedBusOptions options;
  options.clock = clock;
  Line line(options);
  const auto before = clock->now();
  ASSERT_EQ(line.ask(make_ping(1)).size(), 1u);
  // Default Return Delay Time 250 = 500 µs: the manual clock was moved on by the reply.
  EXPECT_EQ(clock->now() - before, std::chrono::microseconds(500));
}

TEST(EmulatedBus, RefusesUnknownInstructionsAndBadWrites) {
  Line line;
  auto replies = line.ask(make_packet(1, Instruction::kRegWrite, from_hex("40 00 01")));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(decode_status(replies[0])->error.code, ErrorCode::kInstruction);
  replies = line.ask(make_write(1, x::kPresentPosition, le_bytes(0, 4)));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(decode_status(replies[0])->error.code, ErrorCode::kAccess);
}

TEST(EmulatedBus, RebootClearsAnErrorAndTheAlertBit) {
  Line line;
  line.emulator.servo(1).inject_hardware_error(x::kOverloadError);
  auto replies = line.ask(make_read(1, x::kHardwareErrorStatus, 1));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(to_hex(replies[0].wire), to_hex(test::golden("CALC_status_alert_hwerr_overload")));
  ASSERT_EQ(line.ask(make_reboot(1)).size(), 1u);
  replies = line.ask(make_read(1, x::kHardwareErrorStatus, 1));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_FALSE(decode_status(replies[0])->error.alert);
}

TEST(EmulatedBus, RecordsWhatItWasSent) {
  Line line;
  line.ask(make_ping(1));
  const auto sent = line.emulator.received();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(to_hex(sent[0].packet.wire), to_hex(test::golden("EM_ping_id1_inst")));
  EXPECT_EQ(line.emulator.stats().bytes_in, 10u);
}

}  // namespace
}  // namespace duo::hardware_bridge
