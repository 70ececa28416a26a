// The message table of `duo topic echo|pub` (cli/message/schema.hpp, value.hpp): every type
// of idl/ is known by both its names, with each field's element and shape as the IDL declares it.
#include <gtest/gtest.h>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {
namespace {

TEST(MessageSchema, KnowsEveryTypeOfOurIdlByBothNames) {
  ASSERT_GE(all_schemas().size(), 40u);
  for (const Schema* s : all_schemas()) {
    SCOPED_TRACE(s->ros_name);
    EXPECT_EQ(find_schema(s->dds_name), s);
    EXPECT_EQ(find_schema(s->ros_name), s);
    EXPECT_FALSE(s->fields.empty());
    for (const auto& f : s->fields) EXPECT_NE(f.primitive.has_value(), f.nested != nullptr);
  }
  EXPECT_EQ(find_schema("std_msgs::msg::dds_::String_"), nullptr);
  EXPECT_EQ(find_schema("geometry_msgs/msg/Nothing"), nullptr);
}

TEST(MessageSchema, FieldsHaveTheirIdlElementAndShape) {
  const Schema* odom = find_schema("nav_msgs::msg::dds_::Odometry_");
  ASSERT_NE(odom, nullptr);
  ASSERT_NE(odom->field("header"), nullptr);
  EXPECT_EQ(odom->field("header")->nested, find_schema("std_msgs/msg/Header"));
  EXPECT_EQ(odom->field("child_frame_id")->primitive, Primitive::kString);
  const Field* covariance =
      odom->field("pose")->nested->field("covariance");  // geometry_msgs/PoseWithCovariance
  ASSERT_NE(covariance, nullptr);
  EXPECT_EQ(covariance->shape, Field::Shape::kArray);
  EXPECT_EQ(covariance->size, 36u);
  EXPECT_EQ(covariance->type_text(), "float64[36]");

  const Schema* status = find_schema("duo_msgs/msg/ControllerStatus");
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->field("delta_x")->type_text(), "float64[<=4]");
  EXPECT_EQ(status->field("loop")->type_text(), "duo_msgs/LoopStats");
  EXPECT_EQ(status->field("stamp")->type_text(), "builtin_interfaces/Time");
  EXPECT_EQ(find_schema("sensor_msgs/msg/JointState")->field("name")->type_text(), "string[]");
  EXPECT_EQ(find_schema("duo_msgs/msg/WheelTorque")->field("seq")->primitive, Primitive::kUint32);
}

TEST(MessageValue, DefaultIsAZeroedMessageWithArraysAtLengthAndEmptySequences) {
  const Value odom = default_value(*find_schema("nav_msgs/msg/Odometry"));
  const Value* pose = odom.field("pose");
  ASSERT_NE(pose, nullptr);
  const Value* covariance = pose->field("covariance");
  ASSERT_NE(covariance, nullptr);
  ASSERT_EQ(covariance->list().size(), 36u);
  EXPECT_EQ(std::get<double>(covariance->list()[35].data), 0.0);
  EXPECT_EQ(std::get<std::string>(odom.field("header")->field("frame_id")->data), "");
  EXPECT_EQ(std::get<std::int64_t>(odom.field("header")->field("stamp")->field("sec")->data), 0);
  EXPECT_EQ(std::get<std::uint64_t>(odom.field("header")->field("stamp")->field("nanosec")->data),
            0u);
  const Value joints = default_value(*find_schema("sensor_msgs/msg/JointState"));
  EXPECT_TRUE(joints.field("position")->list().empty());
  EXPECT_EQ(joints.field("nothing"), nullptr);
}

}  // namespace
}  // namespace duo::message
