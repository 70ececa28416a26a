// The latched stop's rules (docs/control.md, "The latched stop").

#include <gtest/gtest.h>

#include "duo/common/stop_latch.hpp"

namespace duo::common {
namespace {

StopCommand command(std::int64_t stamp, bool engage, std::string robot = "",
                    std::string who = "operator", std::string why = "check the net") {
  return {stamp, std::move(who), std::move(why), engage, std::move(robot)};
}

TEST(StopLatchTest, StartsReleasedWithNothingToRelay) {
  const StopLatch latch("left", "bridge-left");
  EXPECT_FALSE(latch.engaged());
  EXPECT_FALSE(latch.deciding());
  EXPECT_FALSE(latch.relay());
  EXPECT_EQ(latch.reason(), "");
}

TEST(StopLatchTest, EngagesUntilANewerRelease) {
  StopLatch latch("left", "bridge-left");
  EXPECT_TRUE(latch.apply(command(100, true)));
  EXPECT_TRUE(latch.engaged());
  EXPECT_EQ(latch.reason(), "stop from operator: check the net");
  EXPECT_FALSE(latch.apply(command(100, true)));  // heard again (the second reader)
  EXPECT_TRUE(latch.apply(command(200, false, "", "operator", "carry on")));
  EXPECT_FALSE(latch.engaged());
  EXPECT_EQ(latch.reason(), "");
  EXPECT_EQ(latch.deciding()->why, "carry on");
}

TEST(StopLatchTest, TheNewestWinsAndALateOldCommandChangesNothing) {
  StopLatch latch("left", "controller-left");
  ASSERT_TRUE(latch.apply(command(100, true)));
  ASSERT_TRUE(latch.apply(command(200, false)));
  // The stop's relay from a bridge arrives after the release.
  EXPECT_FALSE(latch.apply(command(100, true, "left", "bridge-left", "relay of operator: x")));
  EXPECT_FALSE(latch.engaged());
  EXPECT_EQ(latch.deciding()->stamp_ns, 200);
  // A newer stop of the same state becomes the deciding one, without a change.
  ASSERT_TRUE(latch.apply(command(300, true)));
  EXPECT_FALSE(latch.apply(command(400, true, "", "demo", "mission fault")));
  EXPECT_EQ(latch.reason(), "stop from demo: mission fault");
}

TEST(StopLatchTest, AppliesOnlyCommandsForEveryRobotOrItsOwn) {
  StopLatch left("left", "bridge-left");
  StopLatch right("right", "bridge-right");
  EXPECT_TRUE(left.apply(command(100, true, "left")));
  EXPECT_FALSE(right.apply(command(100, true, "left")));
  EXPECT_FALSE(right.engaged());
  EXPECT_TRUE(right.apply(command(200, true, "")));
  EXPECT_FALSE(left.apply(command(200, true, "")));  // still engaged: no change
  EXPECT_TRUE(left.apply(command(300, false, "left")));
  EXPECT_TRUE(right.engaged());
}

TEST(StopLatchTest, ItsOwnRelayChangesNothing) {
  StopLatch latch("left", "bridge-left");
  ASSERT_TRUE(latch.apply(command(100, true)));
  const auto relay = latch.relay();
  ASSERT_TRUE(relay);
  ASSERT_TRUE(latch.apply(command(200, false)));
  // Its own old relay is ignored even were it newer: a holder never decides for itself.
  StopCommand own = *relay;
  own.stamp_ns = 300;
  EXPECT_FALSE(latch.apply(own));
  EXPECT_FALSE(latch.engaged());
}

TEST(StopLatchTest, ARelayKeepsTheStampAndNamesTheOriginalSender) {
  StopLatch bridge("left", "bridge-left");
  ASSERT_TRUE(bridge.apply(command(100, true, "", "operator", "check the net")));
  const StopCommand relay = *bridge.relay();
  EXPECT_EQ(relay.stamp_ns, 100);
  EXPECT_TRUE(relay.engage);
  EXPECT_EQ(relay.robot, "left");
  EXPECT_EQ(relay.who, "bridge-left");
  EXPECT_EQ(relay.why, "relay of operator: check the net");
  // A newcomer that hears only the relay reports the operator's reason, and relays the
  // operator too, not the chain.
  StopLatch controller("left", "controller-left");
  ASSERT_TRUE(controller.apply(relay));
  EXPECT_EQ(controller.reason(), "stop from operator: check the net");
  EXPECT_EQ(controller.relay()->why, "relay of operator: check the net");
  EXPECT_EQ(controller.relay()->who, "controller-left");
}

TEST(StopLatchTest, AReasonWithoutWhyReadsWell) {
  StopLatch latch("right", "controller-right");
  ASSERT_TRUE(latch.apply(command(1, true, "", "demo", "")));
  EXPECT_EQ(latch.reason(), "stop from demo");
  ASSERT_TRUE(latch.apply(relay_of(command(2, false), "bridge-right", "right")));
  ASSERT_TRUE(latch.apply(relay_of(command(3, true, "", "demo", ""), "bridge-right", "right")));
  EXPECT_EQ(latch.reason(), "stop from demo");
}

}  // namespace
}  // namespace duo::common
