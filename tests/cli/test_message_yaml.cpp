// duo topic pub's YAML (cli/message/yaml_reader.*): fields given and defaults elsewhere, as
// ros2 topic pub; `now`, `auto` and `seq` vary per message; and each wrong input is refused with
// one line naming the path and what was expected.
#include <gtest/gtest.h>

#include <cmath>

#include "duo/message/yaml_reader.hpp"

namespace duo::message {
namespace {

const Schema& type(const char* name) {
  const Schema* s = find_message_type(name);
  if (!s) throw std::runtime_error(std::string("no type ") + name);
  return *s;
}

std::string refusal(const char* type_name, const char* yaml) {
  try {
    read_message(type(type_name), yaml);
  } catch (const YamlError& e) {
    return e.what();
  }
  return "(accepted)";
}

double number(const Value& v) { return std::get<double>(v.data); }

TEST(MessageYaml, SetsTheFieldsGivenAndLeavesTheRestAtTheirDefaults) {
  const auto t = read_message(type("geometry_msgs/msg/PoseStamped"),
                              "{header: {frame_id: map}, pose: {position: {x: 1.5, y: -2}}}");
  const Value& pose = *t.value.field("pose");
  EXPECT_EQ(number(*pose.field("position")->field("x")), 1.5);
  EXPECT_EQ(number(*pose.field("position")->field("y")), -2.0);
  EXPECT_EQ(number(*pose.field("position")->field("z")), 0.0);
  EXPECT_EQ(number(*pose.field("orientation")->field("w")), 0.0);
  EXPECT_EQ(std::get<std::string>(t.value.field("header")->field("frame_id")->data), "map");
  EXPECT_TRUE(t.now.empty());
  EXPECT_TRUE(t.seq.empty());
  for (const char* empty : {"", "{}", "# nothing\n"}) {
    EXPECT_EQ(flow_yaml(read_message(type("geometry_msgs/msg/Pose"), empty).value),
              flow_yaml(default_value(type("geometry_msgs/msg/Pose"))));
  }
}

TEST(MessageYaml, ReadsEveryKindOfField) {
  const auto t = read_message(type("duo_msgs/msg/ControllerStatus"),
                              "{robot: 'left', plan_id: 4294967295, plan_time: -1e-3, "
                              "saturated: true, delta_x: [1, 2.5], loop: {cycles: 0x10}}");
  EXPECT_EQ(std::get<std::uint64_t>(t.value.field("plan_id")->data), 4294967295u);
  EXPECT_EQ(number(*t.value.field("plan_time")), -1e-3);
  EXPECT_TRUE(std::get<bool>(t.value.field("saturated")->data));
  ASSERT_EQ(t.value.field("delta_x")->list().size(), 2u);
  EXPECT_EQ(std::get<std::uint64_t>(t.value.field("loop")->field("cycles")->data), 16u);
  const auto grid = read_message(type("nav_msgs/OccupancyGrid"), "data: [-128, 0, 127]");
  EXPECT_EQ(std::get<std::int64_t>(grid.value.field("data")->list()[0].data), -128);
  const auto inf = read_message(type("geometry_msgs/Point"), "{x: .inf, y: -.inf, z: .nan}");
  EXPECT_TRUE(std::isinf(number(*inf.value.field("x"))));
  EXPECT_TRUE(std::isnan(number(*inf.value.field("z"))));
}

TEST(MessageYaml, NowIsEachMessagesSendTimeAndAnUngivenSeqCountsFromOne) {
  const auto t = read_message(type("duo_msgs/WheelTorque"), "{stamp: now, left: 0.1, right: 0.1}");
  ASSERT_EQ(t.now.size(), 1u);
  ASSERT_EQ(t.seq.size(), 1u);
  const Value first = t.make(1, 1700000000, 5);
  const Value third = t.make(3, 1700000001, 6);
  EXPECT_EQ(std::get<std::uint64_t>(first.field("seq")->data), 1u);
  EXPECT_EQ(std::get<std::uint64_t>(third.field("seq")->data), 3u);
  EXPECT_EQ(std::get<std::int64_t>(third.field("stamp")->field("sec")->data), 1700000001);
  EXPECT_EQ(std::get<std::uint64_t>(third.field("stamp")->field("nanosec")->data), 6u);
  // pose_stamp was not `now`: it stays at its default.
  EXPECT_EQ(std::get<std::int64_t>(third.field("pose_stamp")->field("sec")->data), 0);
  EXPECT_EQ(number(*third.field("left")), 0.1);

  const auto fixed = read_message(type("duo_msgs/WheelTorque"), "seq: 9");
  EXPECT_TRUE(fixed.seq.empty());
  EXPECT_EQ(std::get<std::uint64_t>(fixed.make(5, 0, 0).field("seq")->data), 9u);

  // A Header `auto` stamps its stamp; a Time inside a list takes `now` too.
  const auto path = read_message(type("nav_msgs/msg/Path"),
                                 "{header: auto, poses: [{header: {stamp: now}}, {}]}");
  ASSERT_EQ(path.now.size(), 2u);
  const Value p = path.make(1, 42, 0);
  EXPECT_EQ(std::get<std::int64_t>(p.field("header")->field("stamp")->field("sec")->data), 42);
  const auto& poses = p.field("poses")->list();
  EXPECT_EQ(std::get<std::int64_t>(poses[0].field("header")->field("stamp")->field("sec")->data),
            42);
  EXPECT_EQ(std::get<std::int64_t>(poses[1].field("header")->field("stamp")->field("sec")->data),
            0);
}

TEST(MessageYaml, RefusesWithOneLineNamingThePathAndWhatWasExpected) {
  EXPECT_EQ(refusal("geometry_msgs/PoseStamped", "pose: {position: {x: abc}}"),
            "pose.position.x: expected a float64, got 'abc'");
  EXPECT_EQ(refusal("geometry_msgs/PoseStamped", "pose: {foo: 1}"),
            "pose: no field 'foo' in geometry_msgs/msg/Pose (fields: position, orientation)");
  EXPECT_EQ(refusal("geometry_msgs/Pose", "{foo: 1}"),
            "no field 'foo' in geometry_msgs/msg/Pose (fields: position, orientation)");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "seq: 1.5"),
            "seq: expected a uint32 in [0, 4294967295], got '1.5'");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "seq: -1"),
            "seq: expected a uint32 in [0, 4294967295], got '-1'");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "seq: '5'"),
            "seq: expected a uint32 in [0, 4294967295], got '5' (quoted: text)");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "left: [1]"), "left: expected a float64, got a list");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "left:"),
            "left: expected a float64, got nothing (null)");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "stamp: 5"),
            "stamp: expected a mapping of the fields of builtin_interfaces/msg/Time or now, "
            "got '5'");
  EXPECT_EQ(refusal("duo_msgs/WheelTorque", "stamp: {sec: 2147483648}"),
            "stamp.sec: expected an int32 in [-2147483648, 2147483647], got '2147483648'");
  EXPECT_EQ(refusal("nav_msgs/OccupancyGrid", "data: [1, 300]"),
            "data[1]: expected an int8 in [-128, 127], got '300'");
  EXPECT_EQ(refusal("duo_msgs/BridgeStatus", "servos: [{id: 256}]"),
            "servos[0].id: expected a uint8 in [0, 255], got '256'");
  EXPECT_EQ(refusal("duo_msgs/ControllerStatus", "saturated: 1"),
            "saturated: expected a bool (true or false), got '1'");
  EXPECT_EQ(refusal("duo_msgs/ControllerStatus", "delta_x: [1, 2, 3, 4, 5]"),
            "delta_x: expected at most 4 elements (float64[<=4]), got 5");
  EXPECT_EQ(refusal("duo_msgs/ControllerStatus", "delta_x: 1"),
            "delta_x: expected a list (float64[<=4]), got '1'");
  EXPECT_EQ(refusal("nav_msgs/Odometry", "pose: {covariance: [1, 2]}"),
            "pose.covariance: expected exactly 36 elements (float64[36]), got 2");
  EXPECT_EQ(refusal("geometry_msgs/Point", "[1, 2, 3]"),
            "expected a mapping of the fields of geometry_msgs/msg/Point, got a list");
  EXPECT_EQ(refusal("geometry_msgs/Point", "{x: 1"),
            "bad YAML: end of map flow not found (line 1, column 1)");
  EXPECT_EQ(refusal("sensor_msgs/JointState", "name: [a, [b]]"),
            "name[1]: expected a string, got a list");
  EXPECT_EQ(refusal("sensor_msgs/JointState", "effort: [1e39]"), "(accepted)");
  EXPECT_EQ(refusal("sensor_msgs/msg/LaserScan", "range_min: 1e39"),
            "range_min: expected a float32 (at most 3.4e38 in magnitude), got '1e39'");
}

TEST(MessageYaml, TypesByTheirRosNameTheShortFormOrTheDdsName) {
  const Schema* torque = find_schema("duo_msgs/msg/WheelTorque");
  ASSERT_NE(torque, nullptr);
  EXPECT_EQ(find_message_type("duo_msgs/msg/WheelTorque"), torque);
  EXPECT_EQ(find_message_type("duo_msgs/WheelTorque"), torque);
  EXPECT_EQ(find_message_type("duo_msgs::msg::dds_::WheelTorque_"), torque);
  EXPECT_EQ(find_message_type("duo_msgs/Nothing"), nullptr);
  EXPECT_EQ(find_message_type("WheelTorque"), nullptr);
  EXPECT_EQ(find_message_type("duo_msgs/x/WheelTorque"), nullptr);
}

TEST(MessageYaml, TheFlowLineReadsBackToTheSameMessage) {
  const Schema& odom = type("nav_msgs/msg/Odometry");
  const auto t = read_message(
      odom,
      "{header: {frame_id: \"it's\"}, child_frame_id: b, pose: {pose: {position: {x: 0.1}},"
      " covariance: [" +
          [] {
            std::string c;
            for (int i = 0; i < 36; ++i) c += (i ? "," : "") + std::to_string(i);
            return c;
          }() +
          "]}}");
  const std::string line = flow_yaml(t.value);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("frame_id: 'it''s'"), std::string::npos) << line;
  EXPECT_NE(line.find("x: 0.1,"), std::string::npos) << line;
  EXPECT_EQ(flow_yaml(read_message(odom, line).value), line);
}

}  // namespace
}  // namespace duo::message
