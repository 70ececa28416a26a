// duo-sim's stdout contract as the demo reads it: pty and lidar lines, ready (with its arrival
// time), the summary's contact counts.
#include <gtest/gtest.h>

#include "demo/sim_output.hpp"

namespace duo::cli::demo {
namespace {

TEST(DemoSimOutputTest, ReadsPortsReadyAndSummary) {
  SimOutput o;
  o.on_line("pty left /dev/pts/3 /tmp/duo/left", 10.0);
  o.on_line("pty right /dev/pts/4", 10.1);  // no --pty-dir: the device itself
  o.on_line("lidar left /dev/pts/5 /tmp/duo/left-lidar", 10.2);
  o.on_line("lidar right /dev/pts/6", 10.3);
  EXPECT_FALSE(o.state().ready);
  o.on_line("ready", 12.5);
  o.on_line("something else", 13.0);
  o.on_line(
      R"(summary {"contacts":{"robot_robot":1,"robot_obstacle":2,"robot_object":5},"real_time_factor":1.0,"sim_time":3,"wall_time":3})",
      20.0);
  const auto s = o.state();
  EXPECT_EQ(s.ports.at("left"), "/tmp/duo/left");
  EXPECT_EQ(s.ports.at("right"), "/dev/pts/4");
  EXPECT_EQ(s.ports.size(), 2u);  // the scanners are not the servos
  EXPECT_EQ(s.lidar_ports.at("left"), "/tmp/duo/left-lidar");
  EXPECT_EQ(s.lidar_ports.at("right"), "/dev/pts/6");
  EXPECT_TRUE(s.ready);
  EXPECT_DOUBLE_EQ(s.ready_wall, 12.5);
  ASSERT_TRUE(s.summary.has_value());
  EXPECT_EQ(s.summary->robot_robot, 1);
  EXPECT_EQ(s.summary->robot_obstacle, 2);
  EXPECT_EQ(s.summary->robot_object, 5);
  EXPECT_TRUE(s.bad_line.empty());
}

TEST(DemoSimOutputTest, KeepsTheFirstLineThatBreaksTheContract) {
  SimOutput o;
  o.on_line("pty left", 1.0);
  o.on_line("lidar right", 1.5);
  o.on_line("summary {not json", 2.0);
  const auto s = o.state();
  EXPECT_EQ(s.bad_line, "pty left");
  EXPECT_TRUE(s.ports.empty());
  EXPECT_TRUE(s.lidar_ports.empty());
  EXPECT_FALSE(s.summary.has_value());
}

}  // namespace
}  // namespace duo::cli::demo
