// duo topic delay's DDS-free half (cli/message/delay.*): where each type keeps its stamp,
// ros2 topic delay's window over synthetic ages, and its line.
#include <gtest/gtest.h>

#include "duo/message/delay.hpp"

namespace duo::message {
namespace {

using Path = std::vector<std::string>;

TEST(DelayStamp, IsTheHeaderStampElseATopLevelStamp) {
  EXPECT_EQ(stamp_path(*find_schema("geometry_msgs/msg/PoseStamped")), (Path{"header", "stamp"}));
  EXPECT_EQ(stamp_path(*find_schema("nav_msgs/msg/Odometry")), (Path{"header", "stamp"}));
  EXPECT_EQ(stamp_path(*find_schema("duo_msgs/msg/WheelTorque")), Path{"stamp"});
  EXPECT_EQ(stamp_path(*find_schema("duo_msgs/msg/ControllerStatus")), Path{"stamp"});
  EXPECT_EQ(stamp_path(*find_schema("geometry_msgs/msg/Point")), std::nullopt);
  EXPECT_EQ(stamp_path(*find_schema("duo_msgs/msg/PlanCancel")), std::nullopt);
  // A Time itself has no stamp: its fields are sec and nanosec.
  EXPECT_EQ(stamp_path(*find_schema("builtin_interfaces/msg/Time")), std::nullopt);

  Value torque = default_value(*find_schema("duo_msgs/msg/WheelTorque"));
  torque.field("stamp")->field("sec")->data = std::int64_t{1766554800};
  torque.field("stamp")->field("nanosec")->data = std::uint64_t{250000000};
  EXPECT_EQ(stamp_ns(torque, {"stamp"}), 1766554800250000000);
}

TEST(DelayWindow, TheFirstMessageOnlyStartsTheWindowAsInRos2) {
  DelayWindow w(10);
  w.add(1'000'000'000, 999'000'000);
  EXPECT_FALSE(w.stats());
  w.add(2'000'000'000, 1'999'000'000);  // 1 ms old
  w.add(3'000'000'000, 2'997'000'000);  // 3 ms old
  const auto s = w.stats();
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->mean_s, 0.002, 1e-12);
  EXPECT_NEAR(s->min_s, 0.001, 1e-12);
  EXPECT_NEAR(s->max_s, 0.003, 1e-12);
  EXPECT_NEAR(s->std_dev_s, 0.001, 1e-12);
  EXPECT_EQ(s->window, 2u);
  EXPECT_EQ(format_delay(*s),
            "average delay: 0.002\n\tmin: 0.001s max: 0.003s std dev: 0.00100s window: 2\n");
}

TEST(DelayWindow, KeepsTheLastNAgesAndRestartsWhenTheClockGoesBack) {
  DelayWindow w(3);
  w.add(0, 0);
  for (int i = 1; i <= 5; ++i) w.add(i * 1'000'000'000LL, i * 1'000'000'000LL - i * 1'000'000LL);
  auto s = w.stats();
  ASSERT_TRUE(s);
  EXPECT_EQ(s->window, 3u);
  EXPECT_NEAR(s->min_s, 0.003, 1e-12);  // ages 3, 4, 5 ms
  EXPECT_NEAR(s->max_s, 0.005, 1e-12);
  EXPECT_EQ(w.counted(), 5u);
  w.add(-1, -2);  // before the window's start: it starts again
  EXPECT_FALSE(w.stats());
}

TEST(DelayWindow, NegativeAgesAreKeptAsRos2Does) {
  // A stamp in the future (a clock ahead of ours): the age is negative, not dropped.
  DelayWindow w(10);
  w.add(0, 0);
  w.add(1'000'000'000, 1'500'000'000);
  ASSERT_TRUE(w.stats());
  EXPECT_EQ(format_delay(*w.stats()),
            "average delay: -0.500\n\tmin: -0.500s max: -0.500s std dev: 0.00000s window: 1\n");
}

}  // namespace
}  // namespace duo::message
