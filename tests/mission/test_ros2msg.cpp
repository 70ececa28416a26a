// The ros2msg definitions generated from idl/: ROS 2's own types come out as ROS 2's .msg
// files list their fields (comments, blank lines and default values aside), and every struct
// of idl/ has one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "duo/mission/ros2msg.hpp"

namespace {

using duo::mission::find_message_definition;

std::string fields_of(const std::string& name) {
  const auto* d = find_message_definition(name);
  if (d == nullptr) return "<none: " + name + ">";
  return d->fields;
}

TEST(Ros2Msg, RosTypesHaveTheirRos2FieldLists) {
  // As in ROS 2's builtin_interfaces, std_msgs, geometry_msgs, sensor_msgs and nav_msgs.
  EXPECT_EQ(fields_of("builtin_interfaces/msg/Time"), "int32 sec\nuint32 nanosec\n");
  EXPECT_EQ(fields_of("std_msgs/msg/Header"), "builtin_interfaces/Time stamp\nstring frame_id\n");
  EXPECT_EQ(fields_of("geometry_msgs/msg/PoseStamped"), "std_msgs/Header header\nPose pose\n");
  EXPECT_EQ(fields_of("geometry_msgs/msg/Pose"), "Point position\nQuaternion orientation\n");
  EXPECT_EQ(fields_of("geometry_msgs/msg/PoseWithCovariance"),
            "Pose pose\nfloat64[36] covariance\n");
  EXPECT_EQ(fields_of("sensor_msgs/msg/JointState"),
            "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
            "float64[] effort\n");
  EXPECT_EQ(fields_of("nav_msgs/msg/Odometry"),
            "std_msgs/Header header\nstring child_frame_id\n"
            "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n");
  EXPECT_EQ(fields_of("nav_msgs/msg/OccupancyGrid"),
            "std_msgs/Header header\nMapMetaData info\nint8[] data\n");
}

TEST(Ros2Msg, FoundByDdsNameAndRosName) {
  const auto* by_dds = find_message_definition("duo_msgs::msg::dds_::ControllerStatus_");
  const auto* by_ros = find_message_definition("duo_msgs/msg/ControllerStatus");
  ASSERT_NE(by_dds, nullptr);
  EXPECT_EQ(by_dds, by_ros);
  EXPECT_EQ(find_message_definition("duo_msgs/msg/NoSuchType"), nullptr);
  // Bounded sequences, booleans and our own nested types.
  const std::string& f = by_dds->fields;
  EXPECT_NE(f.find("\nfloat64[<=4] delta_x\n"), std::string::npos) << f;
  EXPECT_NE(f.find("\nbool saturated\n"), std::string::npos) << f;
  EXPECT_NE(f.find("\nLoopStats loop\n"), std::string::npos) << f;
  EXPECT_TRUE(f.starts_with("builtin_interfaces/Time stamp\nstring robot\n")) << f;
  // Services' halves are types too.
  ASSERT_NE(find_message_definition("duo_msgs::srv::dds_::PlanTask_Request_"), nullptr);
  EXPECT_NE(fields_of("duo_msgs/srv/PlanTask_Request").find("\nBox[] obstacles\n"),
            std::string::npos);
}

TEST(Ros2Msg, FullTextIsRosbag2sWithEveryDependencyOnce) {
  const std::string bar(80, '=');
  const auto* d = find_message_definition("geometry_msgs/msg/PoseStamped");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->full_text,
            "std_msgs/Header header\nPose pose\n"
            "\n" +
                bar +
                "\nMSG: std_msgs/Header\n"
                "builtin_interfaces/Time stamp\nstring frame_id\n"
                "\n" +
                bar +
                "\nMSG: builtin_interfaces/Time\n"
                "int32 sec\nuint32 nanosec\n"
                "\n" +
                bar +
                "\nMSG: geometry_msgs/Pose\n"
                "Point position\nQuaternion orientation\n"
                "\n" +
                bar +
                "\nMSG: geometry_msgs/Point\n"
                "float64 x\nfloat64 y\nfloat64 z\n"
                "\n" +
                bar +
                "\nMSG: geometry_msgs/Quaternion\n"
                "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n");
  // A type needed twice (Odometry: Header, and Vector3 under both halves of the twist) once.
  const auto* odom = find_message_definition("nav_msgs/msg/Odometry");
  ASSERT_NE(odom, nullptr);
  std::size_t headers = 0;
  for (auto p = odom->full_text.find("MSG: std_msgs/Header\n"); p != std::string::npos;
       p = odom->full_text.find("MSG: std_msgs/Header\n", p + 1)) {
    ++headers;
  }
  EXPECT_EQ(headers, 1U);
  EXPECT_NE(odom->full_text.find("MSG: geometry_msgs/Vector3\n"), std::string::npos);
}

TEST(Ros2Msg, EveryStructOfTheIdlHasADefinition) {
  std::size_t structs = 0;
  const std::regex struct_re(R"(struct\s+(\w+)\s*\{)");
  for (const auto& e : std::filesystem::recursive_directory_iterator(DUO_SOURCE_DIR "/idl")) {
    if (e.path().extension() != ".idl") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const auto rel = std::filesystem::relative(e.path().parent_path(), DUO_SOURCE_DIR "/idl");
    for (std::sregex_iterator it(s.begin(), s.end(), struct_re), end; it != end; ++it) {
      ++structs;
      const std::string ros = rel.string() + "/" + (*it)[1].str();
      EXPECT_NE(find_message_definition(ros), nullptr) << ros;
    }
  }
  EXPECT_GT(structs, 30U);
  EXPECT_EQ(duo::mission::all_message_definitions().size(), structs);
}

TEST(Ros2Msg, RosTypeNameMapsDdsNames) {
  EXPECT_EQ(duo::mission::ros_type_name("nav_msgs::msg::dds_::Odometry_"), "nav_msgs/msg/Odometry");
  EXPECT_EQ(duo::mission::ros_type_name("duo_msgs::srv::dds_::PlanTask_Request_"),
            "duo_msgs/srv/PlanTask_Request");
  EXPECT_EQ(duo::mission::ros_type_name("SomeOtherType"), "SomeOtherType");
}

}  // namespace
