// duo topic echo's printer (cli/message/printer.*, scalar_text.*): what ros2 topic echo
// (Humble: rosidl_runtime_py's message_to_yaml / message_to_csv, PyYAML, Python's float repr)
// prints, on values built by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "duo/message/printer.hpp"
#include "duo/message/scalar_text.hpp"

namespace duo::message {
namespace {

using ::testing::HasSubstr;

TEST(PythonFloat, IsTheShortestRoundTripInPythonsLayout) {
  EXPECT_EQ(python_float(1.0), "1.0");
  EXPECT_EQ(python_float(0.1), "0.1");
  EXPECT_EQ(python_float(-2.5), "-2.5");
  EXPECT_EQ(python_float(0.0), "0.0");
  EXPECT_EQ(python_float(-0.0), "-0.0");
  EXPECT_EQ(python_float(1e-9), "1e-09");
  EXPECT_EQ(python_float(0.0001), "0.0001");
  EXPECT_EQ(python_float(0.00001), "1e-05");
  EXPECT_EQ(python_float(1.5e-7), "1.5e-07");
  EXPECT_EQ(python_float(1e16), "1e+16");
  EXPECT_EQ(python_float(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(python_float(123.456), "123.456");
  EXPECT_EQ(python_float(1e300), "1e+300");
  EXPECT_EQ(python_float(static_cast<double>(0.1f)), "0.10000000149011612");
  EXPECT_EQ(python_float(std::nan("")), "nan");
  EXPECT_EQ(python_float(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(YamlFloat, IsPyYamlsFloat) {
  EXPECT_EQ(yaml_float(1.0), "1.0");
  EXPECT_EQ(yaml_float(1e-9), "1.0e-09");
  EXPECT_EQ(yaml_float(1.5e-7), "1.5e-07");
  EXPECT_EQ(yaml_float(1e16), "1.0e+16");
  EXPECT_EQ(yaml_float(std::nan("")), ".nan");
  EXPECT_EQ(yaml_float(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(yaml_float(-std::numeric_limits<double>::infinity()), "-.inf");
}

TEST(YamlString, IsPlainOnlyWhenItReadsBackAsTheSameString) {
  EXPECT_EQ(yaml_string("map"), "map");
  EXPECT_EQ(yaml_string("odom/base_link"), "odom/base_link");
  EXPECT_EQ(yaml_string("s1/é"), "s1/é");
  EXPECT_EQ(yaml_string("a b"), "a b");
  EXPECT_EQ(yaml_string("a:b"), "a:b");
  EXPECT_EQ(yaml_string(""), "''");
  EXPECT_EQ(yaml_string("true"), "'true'");
  EXPECT_EQ(yaml_string("no"), "'no'");
  EXPECT_EQ(yaml_string("null"), "'null'");
  EXPECT_EQ(yaml_string("~"), "'~'");
  EXPECT_EQ(yaml_string("12"), "'12'");
  EXPECT_EQ(yaml_string("1.5"), "'1.5'");
  EXPECT_EQ(yaml_string("2026-12-24"), "'2026-12-24'");
  EXPECT_EQ(yaml_string("a: b"), "'a: b'");
  EXPECT_EQ(yaml_string("a #b"), "'a #b'");
  EXPECT_EQ(yaml_string("- x"), "'- x'");
  EXPECT_EQ(yaml_string("*x"), "'*x'");
  EXPECT_EQ(yaml_string(" x"), "' x'");
  EXPECT_EQ(yaml_string("x "), "'x '");
  EXPECT_EQ(yaml_string("it's: here"), "'it''s: here'");
  EXPECT_EQ(yaml_string("..."), "'...'");
  EXPECT_EQ(yaml_string("a\tb"), "\"a\\tb\"");
  EXPECT_EQ(yaml_string(std::string("a\0b", 3)), "\"a\\0b\"");
  EXPECT_EQ(yaml_string("\x1b[1m"), "\"\\e[1m\"");
  EXPECT_EQ(yaml_string("\xff"), "\"\\xFF\"");
  EXPECT_EQ(yaml_string("two\nlines", 2), "'two\n\n  lines'");
  EXPECT_EQ(yaml_string("two\n\nlines", 4), "'two\n\n\n    lines'");
}

TEST(PythonRepr, QuotesAsPythonDoes) {
  EXPECT_EQ(python_repr("a"), "'a'");
  EXPECT_EQ(python_repr("it's"), "\"it's\"");
  EXPECT_EQ(python_repr("a\nb"), "'a\\nb'");
  EXPECT_EQ(python_repr("é"), "'é'");
}

Value time_value(std::int64_t sec, std::uint64_t nanosec) {
  return {Fields{{"sec", {sec}}, {"nanosec", {nanosec}}}};
}

Value pose_stamped() {
  Value v = default_value(*find_schema("geometry_msgs/msg/PoseStamped"));
  *v.field("header")->field("stamp") = time_value(1766554800, 500000000);
  v.field("header")->field("frame_id")->data = std::string("map");
  Value& position = *v.field("pose")->field("position");
  position.field("x")->data = 1.5;
  position.field("y")->data = -0.25;
  position.field("z")->data = 1e-9;
  v.field("pose")->field("orientation")->field("w")->data = 1.0;
  return v;
}

TEST(MessageYaml, PoseStampedIsRos2sLayout) {
  EXPECT_EQ(to_yaml(pose_stamped(), *find_schema("geometry_msgs/msg/PoseStamped"), {}),
            "header:\n"
            "  stamp:\n"
            "    sec: 1766554800\n"
            "    nanosec: 500000000\n"
            "  frame_id: map\n"
            "pose:\n"
            "  position:\n"
            "    x: 1.5\n"
            "    y: -0.25\n"
            "    z: 1.0e-09\n"
            "  orientation:\n"
            "    x: 0.0\n"
            "    y: 0.0\n"
            "    z: 0.0\n"
            "    w: 1.0\n");
}

Value joint_state() {
  Value v = default_value(*find_schema("sensor_msgs/msg/JointState"));
  v.field("name")->list() = {Value{std::string("left")}, Value{std::string("")}};
  v.field("position")->list() = {Value{0.5}, Value{2.0}};
  return v;
}

TEST(MessageYaml, SequencesAreDashItemsAndEmptyOnesBrackets) {
  EXPECT_EQ(to_yaml(joint_state(), *find_schema("sensor_msgs/msg/JointState"), {}),
            "header:\n"
            "  stamp:\n"
            "    sec: 0\n"
            "    nanosec: 0\n"
            "  frame_id: ''\n"
            "name:\n"
            "- left\n"
            "- ''\n"
            "position:\n"
            "- 0.5\n"
            "- 2.0\n"
            "velocity: []\n"
            "effort: []\n");
}

TEST(MessageYaml, SequencesOfMessagesIndentTheirFieldsUnderTheDash) {
  Value path = default_value(*find_schema("nav_msgs/msg/Path"));
  path.field("poses")->list() = {pose_stamped()};
  const std::string yaml = to_yaml(path, *find_schema("nav_msgs/msg/Path"), {});
  EXPECT_THAT(yaml, HasSubstr("poses:\n"
                              "- header:\n"
                              "    stamp:\n"
                              "      sec: 1766554800\n"
                              "      nanosec: 500000000\n"
                              "    frame_id: map\n"
                              "  pose:\n"
                              "    position:\n"
                              "      x: 1.5\n"));
}

TEST(MessageYaml, NoArrAbbreviatesArraysAndSequencesAsRosidlRuntimePy) {
  const Schema& odom = *find_schema("nav_msgs/msg/Odometry");
  const std::string yaml = to_yaml(default_value(odom), odom, {.no_arr = true});
  EXPECT_THAT(yaml, HasSubstr("  covariance: '<array type: double[36]>'\n"));
  EXPECT_EQ(to_yaml(joint_state(), *find_schema("sensor_msgs/msg/JointState"), {.no_arr = true}),
            "header:\n"
            "  stamp:\n"
            "    sec: 0\n"
            "    nanosec: 0\n"
            "  frame_id: ''\n"
            "name: '<sequence type: string, length: 2>'\n"
            "position: '<sequence type: double, length: 2>'\n"
            "velocity: '<sequence type: double, length: 0>'\n"
            "effort: '<sequence type: double, length: 0>'\n");
  const Schema& status = *find_schema("duo_msgs/msg/ControllerStatus");
  Value s = default_value(status);
  s.field("delta_x")->list() = {Value{1.0}, Value{2.0}};
  EXPECT_THAT(to_yaml(s, status, {.no_arr = true}),
              HasSubstr("delta_x: '<sequence type: double[4], length: 2>'\n"));
  const Schema& path = *find_schema("nav_msgs/msg/Path");
  EXPECT_THAT(to_yaml(default_value(path), path, {.no_arr = true}),
              HasSubstr("poses: '<sequence type: geometry_msgs/msg/PoseStamped, length: 0>'\n"));
}

TEST(MessageYaml, LongListsAndStringsAreTruncatedAsRos2sDefault) {
  const Schema& scan = *find_schema("sensor_msgs/msg/LaserScan");
  Value v = default_value(scan);
  v.field("ranges")->list() = List(130, Value{1.0});
  v.field("header")->field("frame_id")->data = std::string(129, 'x');
  const std::string yaml = to_yaml(v, scan, {});
  EXPECT_THAT(yaml, HasSubstr("  frame_id: " + std::string(128, 'x') + "...\n"));
  EXPECT_THAT(yaml, HasSubstr("- 1.0\n- '...'\nintensities: []\n"));
  EXPECT_EQ(std::count(yaml.begin(), yaml.end(), '\n'), 14 + 128 + 1);
  const std::string full = to_yaml(v, scan, {.truncate_length = std::nullopt});
  EXPECT_THAT(full, HasSubstr("  frame_id: " + std::string(129, 'x') + "\n"));
  EXPECT_EQ(std::count(full.begin(), full.end(), '\n'), 14 + 130);
}

TEST(MessageCsv, IsMessageToCsvInFieldOrder) {
  EXPECT_EQ(to_csv(pose_stamped(), *find_schema("geometry_msgs/msg/PoseStamped"), {}),
            "1766554800,500000000,map,1.5,-0.25,1e-09,0.0,0.0,0.0,1.0");
  // As message_to_csv: a comma only after something, so an empty first value drops one.
  EXPECT_EQ(to_csv(joint_state(), *find_schema("sensor_msgs/msg/JointState"), {}),
            "0,0,,left,,0.5,2.0,,");
  Value stop = default_value(*find_schema("duo_msgs/msg/Stop"));
  stop.field("engage")->data = true;
  EXPECT_EQ(to_csv(stop, *find_schema("duo_msgs/msg/Stop"), {}), "0,0,,,True,");
  EXPECT_EQ(to_csv(joint_state(), *find_schema("sensor_msgs/msg/JointState"), {.no_arr = true}),
            "0,0,,<sequence type: string, length: 2>,<sequence type: double, length: 2>,"
            "<sequence type: double, length: 0>,<sequence type: double, length: 0>");
  const Schema& scan = *find_schema("sensor_msgs/msg/LaserScan");
  Value v = default_value(scan);
  v.field("ranges")->list() = List(130, Value{1.0});
  EXPECT_THAT(to_csv(v, scan, {}), HasSubstr(",1.0,1.0,..."));
}

FieldPath path_of(const char* type, const char* path) {
  auto r = resolve_field_path(*find_schema(type), path);
  EXPECT_TRUE(std::holds_alternative<FieldPath>(r)) << std::get<std::string>(r);
  return std::get<FieldPath>(r);
}

TEST(MessageField, APathToAMessagePrintsItsYaml) {
  const FieldPath p = path_of("geometry_msgs/msg/PoseStamped", "pose.position");
  EXPECT_EQ(p.message(), find_schema("geometry_msgs/msg/Point"));
  EXPECT_EQ(echo_text(pose_stamped(), p, false, {}), "x: 1.5\ny: -0.25\nz: 1.0e-09\n---\n");
  EXPECT_EQ(echo_text(pose_stamped(), p, true, {}), "1.5,-0.25,1e-09\n");
}

TEST(MessageField, APathToAValuePrintsPythonsStrOfIt) {
  const Value v = pose_stamped();
  EXPECT_EQ(echo_text(v, path_of("geometry_msgs/msg/PoseStamped", "pose.position.z"), false, {}),
            "1e-09\n---\n");
  EXPECT_EQ(echo_text(v, path_of("geometry_msgs/msg/PoseStamped", ".header..frame_id"), false, {}),
            "map\n---\n");
  EXPECT_EQ(echo_text(joint_state(), path_of("sensor_msgs/msg/JointState", "name"), true, {}),
            "['left', '']\n");
  EXPECT_EQ(echo_text(joint_state(), path_of("sensor_msgs/msg/JointState", "position"), false,
                      {.no_arr = true}),
            "[0.5, 2.0]\n---\n");
}

TEST(MessageField, APathThatIsNotInTheTypeIsRefusedListingTheFields) {
  const Schema& pose = *find_schema("geometry_msgs/msg/PoseStamped");
  EXPECT_EQ(std::get<std::string>(resolve_field_path(pose, "pose.nothing")),
            "--field pose.nothing: geometry_msgs/msg/Pose (pose) has no field 'nothing'; its "
            "fields: position, orientation");
  EXPECT_EQ(std::get<std::string>(resolve_field_path(pose, "nothing")),
            "--field nothing: geometry_msgs/msg/PoseStamped has no field 'nothing'; its fields: "
            "header, pose");
  EXPECT_EQ(std::get<std::string>(resolve_field_path(pose, "header.frame_id.x")),
            "--field header.frame_id.x: header.frame_id is a string, not a message with fields");
  EXPECT_EQ(
      std::get<std::string>(resolve_field_path(*find_schema("nav_msgs/msg/Path"), "poses.header")),
      "--field poses.header: poses is a geometry_msgs/PoseStamped[], not a message with "
      "fields");
  EXPECT_EQ(std::get<std::string>(resolve_field_path(pose, "..")), "--field '..': names no field");
}

}  // namespace
}  // namespace duo::message
