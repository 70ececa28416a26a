// Simulation::reset (duo sim reset): the robots, the net and the objects back exactly where the
// scenario starts them, the emulated servos untouched (their tables, their encoders going on),
// and refused while a wheel is driven.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "duo/hardware_bridge/control_table.hpp"
#include "duo/sim/servo_link.hpp"
#include "duo/sim/simulation.hpp"
#include "duo/test/wait.hpp"

namespace duo::sim {
namespace {

using namespace std::chrono_literals;
namespace x = hardware_bridge::xm430;

// Open floor; a cube just ahead of the left robot, which it pushes; a 3.5 m net between them.
core::Scenario scenario() {
  core::Scenario s;
  s.name = "reset";
  s.grid = core::OccupancyGrid(120, 120, 0.05);
  s.start_left = core::Pose2{2.0, 4.0, 0.0};
  s.start_right = core::Pose2{2.0, 1.0, 0.0};
  core::ObjectSpec cube;
  cube.position = core::Vec2(2.4, 4.0);
  s.objects.push_back(cube);
  return s;
}

SimulationOptions unpaced(const std::filesystem::path& trace = {}) {
  SimulationOptions o;
  o.speed = std::nullopt;  // --speed max
  o.trace = trace;
  return o;
}

hardware_bridge::EmulatedServo& servo(Simulation& sim, Side side, std::uint8_t id) {
  return sim.servo_link(side)->bus().servo(id);
}

void write(hardware_bridge::EmulatedServo& s, std::uint16_t address, std::int64_t value,
           std::size_t size) {
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(value >> (8 * i));
  ASSERT_EQ(s.write(address, bytes, 0ns), hardware_bridge::ErrorCode::kNone) << address;
}

// What a bridge does at start, then a Goal Current on both wheels of the left robot (the
// right wheel is mounted mirrored: its negative current drives forward).
void drive_left(Simulation& sim, std::int16_t goal) {
  for (const auto& [id, sign] : std::array<std::pair<std::uint8_t, int>, 2>{{{1, 1}, {2, -1}}}) {
    auto& s = servo(sim, Side::kLeft, id);
    if (s.table_value(x::kTorqueEnable, 1) == 0) {
      write(s, x::kOperatingMode, x::kCurrentControlMode, 1);
      write(s, x::kTorqueEnable, 1, 1);
    }
    write(s, x::kGoalCurrent, sign * goal, 2);
  }
}

// Present Position as the bus reads it (refreshed from the shaft, as a bridge's read is).
std::int32_t present_position(hardware_bridge::EmulatedServo& s) {
  const auto r = s.read(x::kPresentPosition, 4, 0ns);
  EXPECT_EQ(r.error, hardware_bridge::ErrorCode::kNone);
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4 && i < r.data.size(); ++i) v |= std::uint32_t(r.data[i]) << (8 * i);
  return static_cast<std::int32_t>(v);
}

void steps(Simulation& sim, int n) {
  int left = n;
  sim.run([&] { return left-- > 0; }, {});
}

struct Snapshot {
  std::array<RobotState, 2> robots;
  std::vector<ObjectState> objects;
  std::vector<core::Vec2> net;
};

Snapshot snapshot(const World& w) {
  return {{w.robot(Side::kLeft), w.robot(Side::kRight)}, w.objects(), w.net_points()};
}

void expect_at_start(const Snapshot& now, const Snapshot& start) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(now.robots[i].pose.x, start.robots[i].pose.x) << i;
    EXPECT_DOUBLE_EQ(now.robots[i].pose.y, start.robots[i].pose.y) << i;
    EXPECT_DOUBLE_EQ(now.robots[i].pose.phi, start.robots[i].pose.phi) << i;
    EXPECT_EQ(now.robots[i].v, 0.0) << i;
    EXPECT_EQ(now.robots[i].omega, 0.0) << i;
    EXPECT_EQ(now.robots[i].wheels[0].velocity, 0.0) << i;
  }
  ASSERT_EQ(now.objects.size(), start.objects.size());
  for (std::size_t k = 0; k < now.objects.size(); ++k) {
    EXPECT_DOUBLE_EQ(now.objects[k].position.x(), start.objects[k].position.x()) << k;
    EXPECT_DOUBLE_EQ(now.objects[k].position.y(), start.objects[k].position.y()) << k;
    EXPECT_DOUBLE_EQ(now.objects[k].yaw, start.objects[k].yaw) << k;
  }
  ASSERT_EQ(now.net.size(), start.net.size());
  for (std::size_t k = 0; k < now.net.size(); ++k) {
    EXPECT_NEAR((now.net[k] - start.net[k]).norm(), 0.0, 1e-6) << k;
  }
}

TEST(SimResetTest, PutsRobotsNetAndObjectsBackAndLeavesTheServosAsTheyWere) {
  const auto trace = std::filesystem::temp_directory_path() /
                     ("duo-sim-reset-" + std::to_string(::getpid()) + ".jsonl");
  Simulation sim(scenario(), 3.5, SimParams{}, unpaced(trace));
  const Snapshot start = snapshot(sim.world());

  drive_left(sim, 10);  // ~0.035 N m per wheel
  steps(sim, 1500);
  const Snapshot moved = snapshot(sim.world());
  ASSERT_GT(moved.robots[0].pose.x, 2.3) << "the left robot did not drive: the test proves nothing";
  ASSERT_GT(moved.objects[0].position.x(), 2.45) << "the cube was not pushed";
  ASSERT_GT(sim.world().contacts().robot_object, 0u);

  // Driven: refused, naming the robot, the wheel and the current; nothing moved back.
  const ResetResult refused = sim.reset("test");
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("left robot's left wheel (servo 1)"), std::string::npos)
      << refused.message;
  EXPECT_NE(refused.message.find("Goal Current 10 (26.9 mA)"), std::string::npos)
      << refused.message;
  EXPECT_GT(sim.world().robot(Side::kLeft).pose.x, 2.3);
  EXPECT_EQ(sim.resets(), 0u);

  drive_left(sim, 0);  // the mission ends: zero current, torque still enabled
  steps(sim, 200);
  const double time_before = sim.world().time();
  const auto wheel_angles = sim.world().robot(Side::kLeft).wheels;
  const std::int32_t position_before = present_position(servo(sim, Side::kLeft, 1));
  ASSERT_GT(wheel_angles[0].angle, 1.0);

  const ResetResult done = sim.reset("test");
  ASSERT_TRUE(done.ok) << done.message;
  EXPECT_NE(done.message.find("back at the start"), std::string::npos) << done.message;
  EXPECT_EQ(sim.resets(), 1u);
  expect_at_start(snapshot(sim.world()), start);
  // Time goes on, the contact counts restart.
  EXPECT_EQ(sim.world().time(), time_before);
  EXPECT_EQ(sim.world().contacts().robot_object, 0u);
  // The servos: their settings kept, their encoders where they were (no jump), at rest.
  for (std::uint8_t id : {1, 2}) {
    auto& s = servo(sim, Side::kLeft, id);
    EXPECT_EQ(s.table_value(x::kTorqueEnable, 1), 1) << int(id);
    EXPECT_EQ(s.table_value(x::kOperatingMode, 1), x::kCurrentControlMode) << int(id);
  }
  EXPECT_EQ(sim.world().robot(Side::kLeft).wheels[0].angle, wheel_angles[0].angle);
  EXPECT_EQ(sim.world().robot(Side::kLeft).wheels[1].angle, wheel_angles[1].angle);
  EXPECT_EQ(present_position(servo(sim, Side::kLeft, 1)), position_before);
  EXPECT_GT(position_before, 1000) << "the encoder never moved: the test proves nothing";
  EXPECT_EQ(servo(sim, Side::kLeft, 1).shaft_state().velocity, 0.0);

  // A second run from there is the first one again: the same world, the same torques.
  drive_left(sim, 10);
  steps(sim, 1500);
  EXPECT_NEAR(sim.world().robot(Side::kLeft).pose.x, moved.robots[0].pose.x, 1e-9);
  EXPECT_NEAR(sim.world().objects()[0].position.x(), moved.objects[0].position.x(), 1e-9);

  // The trace tells the runs apart: one reset line, then the start again.
  {
    std::ifstream in(trace);
    std::string line;
    int resets = 0;
    bool next_is_start = false;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line);
      if (next_is_start) {
        EXPECT_DOUBLE_EQ(j.at("left").at("x").get<double>(), 2.0);
        EXPECT_EQ(j.at("contacts").at("robot_object").get<int>(), 0);
        next_is_start = false;
      }
      if (j.value("type", "") == "reset") {
        ++resets;
        EXPECT_DOUBLE_EQ(j.at("t").get<double>(), time_before);
        EXPECT_EQ(j.at("by").get<std::string>(), "test");
        EXPECT_EQ(j.at("reset").get<int>(), 1);
        next_is_start = true;
      }
    }
    EXPECT_EQ(resets, 1);
  }
  std::filesystem::remove(trace);
}

TEST(SimResetTest, AGoalCurrentWithTorqueOffDrivesNothingAndIsNoRefusal) {
  Simulation sim(scenario(), 3.5, SimParams{}, unpaced());
  // A mode change leaves Goal Current at the Current Limit: an idle servo, not a mission.
  write(servo(sim, Side::kRight, 1), x::kOperatingMode, x::kCurrentControlMode, 1);
  ASSERT_NE(servo(sim, Side::kRight, 1).table_value(x::kGoalCurrent, 2), 0);
  const ResetResult r = sim.reset("test");
  EXPECT_TRUE(r.ok) << r.message;
}

TEST(SimResetTest, ARequestIsDoneByTheRunningLoopAndRefusedWithoutOne) {
  Simulation sim(scenario(), 3.5, SimParams{}, unpaced());
  const ResetResult idle = sim.request_reset("test", 2s);
  EXPECT_FALSE(idle.ok);
  EXPECT_EQ(idle.message, "the simulation is not running");

  drive_left(sim, 10);
  std::atomic<bool> stop{false};
  std::atomic<bool> moved{false};
  SimulationOutputs outputs;
  outputs.pose = [&](Side side, const RobotState& s, double) {
    if (side == Side::kLeft && s.pose.x > 2.2) moved = true;
  };
  std::thread loop([&] { sim.run([&] { return !stop.load(); }, outputs); });
  ASSERT_TRUE(test::wait_until([&] { return moved.load(); }, 20s));
  const ResetResult driven = sim.request_reset("test", 5s);
  EXPECT_FALSE(driven.ok);
  EXPECT_NE(driven.message.find("left robot"), std::string::npos) << driven.message;
  drive_left(sim, 0);
  const ResetResult done = sim.request_reset("test", 5s);
  EXPECT_TRUE(done.ok) << done.message;
  stop = true;
  loop.join();
  EXPECT_EQ(sim.resets(), 1u);
  // Back at the start, and at rest since (it was done between steps, never during one).
  EXPECT_NEAR(sim.world().robot(Side::kLeft).pose.x, 2.0, 1e-9);
}

}  // namespace
}  // namespace duo::sim
