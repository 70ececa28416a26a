// duo topic echo's decoder (cli/message/cdr_reader.*): every type of idl/, serialized by its
// generated Fast DDS type support, decodes under its discovered name with every byte used; and
// samples that lie (cut short, counts past their end, strings without their NUL, other
// encapsulations) are refused with the field they broke at, never read past their end.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "duo/message/cdr_reader.hpp"
#include "duo/msgs/typesupport.hpp"
#include "every_type.hpp"
#include "message_fill.hpp"

namespace duo::message {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

template <typename T>
std::vector<std::uint8_t> serialize(T& m) {
  return duo::test::fast_dds_bytes(m);
}

template <typename T>
const Schema& schema_of() {
  typename duo::msgs::PubSubTypeOf<T>::type type;
  const Schema* s = find_schema(type.getName());
  EXPECT_NE(s, nullptr) << type.getName();
  return *s;
}

template <typename T>
Value filled(T& m, unsigned seed = 7) {
  duo::test::Filler(seed).fill(m);
  const auto bytes = serialize(m);
  std::size_t used = 0;
  Value v = decode(schema_of<T>(), bytes, &used);
  EXPECT_EQ(used, bytes.size());
  return v;
}

template <typename T>
class DecodeEveryType : public ::testing::Test {};
TYPED_TEST_SUITE(DecodeEveryType, duo::test::EveryMessageType);

TYPED_TEST(DecodeEveryType, AFilledSampleDecodesUsingEveryByte) {
  TypeParam m;
  duo::test::Filler(7).fill(m);
  const auto bytes = serialize(m);
  const Schema& schema = schema_of<TypeParam>();
  std::size_t used = 0;
  Value v;
  ASSERT_NO_THROW(v = decode(schema, bytes, &used)) << schema.ros_name;
  // Fast DDS writes no padding after the last field: the fields take the sample whole.
  EXPECT_EQ(used, bytes.size()) << schema.ros_name;
  ASSERT_EQ(v.fields().size(), schema.fields.size());
  // And any cut of it is refused, not read past its end.
  for (std::size_t cut = 0; cut + 4 <= bytes.size(); cut += 1 + bytes.size() / 50) {
    const std::span<const std::uint8_t> shorter(bytes.data(), bytes.size() - 4 - cut);
    EXPECT_THROW(decode(schema, shorter), DecodeError) << schema.ros_name << " cut by " << cut;
  }
  // Nor do bytes changed at random make it read out of the sample: it decodes or is refused.
  std::mt19937 rng(11);
  for (int round = 0; round < 200; ++round) {
    auto changed = bytes;
    for (int k = 0; k < 3; ++k) {
      changed[4 + rng() % (changed.size() - 4)] = static_cast<std::uint8_t>(rng());
    }
    try {
      decode(schema, changed);
    } catch (const DecodeError&) {
    }
  }
}

TEST(MessageDecode, PoseStampedHoldsItsValues) {
  geometry_msgs::msg::PoseStamped m;
  const Value v = filled(m);
  const Value& header = *v.field("header");
  EXPECT_EQ(std::get<std::string>(header.field("frame_id")->data), m.header().frame_id());
  EXPECT_EQ(std::get<std::int64_t>(header.field("stamp")->field("sec")->data),
            m.header().stamp().sec());
  EXPECT_EQ(std::get<std::uint64_t>(header.field("stamp")->field("nanosec")->data),
            m.header().stamp().nanosec());
  EXPECT_EQ(std::get<double>(v.field("pose")->field("orientation")->field("w")->data),
            m.pose().orientation().w());
}

TEST(MessageDecode, OdometryHoldsItsCovarianceArray) {
  nav_msgs::msg::Odometry m;
  const Value v = filled(m);
  const List& cov = v.field("twist")->field("covariance")->list();
  ASSERT_EQ(cov.size(), 36u);
  for (std::size_t i = 0; i < 36; ++i) {
    EXPECT_EQ(std::get<double>(cov[i].data), m.twist().covariance()[i]);
  }
  EXPECT_EQ(std::get<std::string>(v.field("child_frame_id")->data), m.child_frame_id());
}

TEST(MessageDecode, LaserScanHoldsFloat32sAndTheirSequences) {
  sensor_msgs::msg::LaserScan m;
  const Value v = filled(m);
  EXPECT_EQ(std::get<double>(v.field("angle_min")->data), static_cast<double>(m.angle_min()));
  const List& ranges = v.field("ranges")->list();
  ASSERT_EQ(ranges.size(), m.ranges().size());
  EXPECT_EQ(std::get<double>(ranges[359].data), static_cast<double>(m.ranges()[359]));
  EXPECT_EQ(v.field("intensities")->list().size(), 3u);
}

TEST(MessageDecode, OccupancyGridHoldsInt8sAndNestedUint32s) {
  nav_msgs::msg::OccupancyGrid m;
  const Value v = filled(m);
  const List& data = v.field("data")->list();
  ASSERT_EQ(data.size(), 257u);
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(std::get<std::int64_t>(data[i].data), m.data()[i]);
  }
  EXPECT_EQ(std::get<std::uint64_t>(v.field("info")->field("width")->data), m.info().width());
}

TEST(MessageDecode, LocalizerStatusHoldsUint64s) {
  duo_msgs::msg::LocalizerStatus m;
  const Value v = filled(m);
  EXPECT_EQ(std::get<std::uint64_t>(v.field("scans")->data), m.scans());
  EXPECT_EQ(std::get<std::uint64_t>(v.field("reconnects")->data), m.reconnects());
  EXPECT_EQ(std::get<std::string>(v.field("port")->data), m.port());
}

TEST(MessageDecode, SequencesOfMessagesAndStringsHoldEachElement) {
  nav_msgs::msg::Path path;
  const Value p = filled(path);
  const List& poses = p.field("poses")->list();
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_EQ(std::get<std::string>(poses[2].field("header")->field("frame_id")->data),
            path.poses()[2].header().frame_id());
  EXPECT_EQ(std::get<double>(poses[1].field("pose")->field("position")->field("y")->data),
            path.poses()[1].pose().position().y());

  sensor_msgs::msg::JointState joints;
  const Value j = filled(joints);
  ASSERT_EQ(j.field("name")->list().size(), 2u);
  EXPECT_EQ(std::get<std::string>(j.field("name")->list()[1].data), joints.name()[1]);

  duo_msgs::msg::Stop stop;
  const Value s = filled(stop);
  EXPECT_EQ(std::get<bool>(s.field("engage")->data), true);
}

TEST(MessageDecode, BigEndianSamplesDecodeToo) {
  // WheelTorque by hand, big endian: Time{1, 2}, left 0.5, right -1.0, seq 7, Time{3, 4}.
  std::vector<std::uint8_t> be = {0x00, 0x00, 0x00, 0x00,  // CDR_BE
                                  0,    0,    0,    1,    0, 0, 0, 2};
  auto put64 = [&](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    for (int i = 7; i >= 0; --i) be.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
  };
  put64(0.5);
  put64(-1.0);
  be.insert(be.end(), {0, 0, 0, 7, 0, 0, 0, 3, 0, 0, 0, 4});
  std::size_t used = 0;
  const Value v = decode(*find_schema("duo_msgs/msg/WheelTorque"), be, &used);
  EXPECT_EQ(used, be.size());
  EXPECT_EQ(std::get<std::int64_t>(v.field("stamp")->field("sec")->data), 1);
  EXPECT_EQ(std::get<double>(v.field("left")->data), 0.5);
  EXPECT_EQ(std::get<double>(v.field("right")->data), -1.0);
  EXPECT_EQ(std::get<std::uint64_t>(v.field("seq")->data), 7u);
  EXPECT_EQ(std::get<std::uint64_t>(v.field("pose_stamp")->field("nanosec")->data), 4u);

  // The same bytes read as little endian are another message: the header decides.
  be[1] = 0x01;
  const Value le = decode(*find_schema("duo_msgs/msg/WheelTorque"), be);
  EXPECT_EQ(std::get<std::int64_t>(le.field("stamp")->field("sec")->data), 0x01000000);
}

std::string decode_error(const char* type, const std::vector<std::uint8_t>& bytes) {
  try {
    decode(*find_schema(type), bytes);
  } catch (const DecodeError& e) {
    return e.what();
  }
  return "(decoded)";
}

TEST(MessageDecode, OtherEncapsulationsAreRefusedByName) {
  const std::vector<std::uint8_t> pl = {0x00, 0x03, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
  EXPECT_EQ(decode_error("builtin_interfaces/msg/Time", pl),
            "encapsulation PL_CDR_LE, not plain CDR (CDR_BE or CDR_LE)");
  const std::vector<std::uint8_t> xcdr2 = {0x00, 0x07, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
  EXPECT_THAT(decode_error("builtin_interfaces/msg/Time", xcdr2), HasSubstr("CDR2_LE"));
  EXPECT_THAT(decode_error("builtin_interfaces/msg/Time", {0x00}), HasSubstr("4-byte header"));
}

TEST(MessageDecode, ATruncatedSampleNamesTheFieldItEndsIn) {
  geometry_msgs::msg::PoseStamped m;
  duo::test::Filler(3).fill(m);
  auto bytes = serialize(m);
  bytes.resize(bytes.size() - 4);  // into orientation.w
  EXPECT_THAT(decode_error("geometry_msgs/msg/PoseStamped", bytes),
              StartsWith("pose.orientation.w: the sample ends at byte"));
}

TEST(MessageDecode, AStringLongerThanTheSampleIsRefusedUnread) {
  geometry_msgs::msg::PoseStamped m;
  m.header().frame_id("map");
  auto bytes = serialize(m);
  // frame_id's length is at body offset 8 (after the stamp): claim 4000 bytes.
  bytes[4 + 8] = 0xA0;
  bytes[4 + 9] = 0x0F;
  EXPECT_THAT(decode_error("geometry_msgs/msg/PoseStamped", bytes),
              StartsWith("header.frame_id: a string of 4000 bytes in the"));
}

TEST(MessageDecode, AStringWithoutItsNulIsRefused) {
  geometry_msgs::msg::PoseStamped m;
  m.header().frame_id("map");
  auto bytes = serialize(m);
  bytes[4 + 12 + 3] = 'x';  // "map\0" -> "mapx"
  EXPECT_EQ(decode_error("geometry_msgs/msg/PoseStamped", bytes),
            "header.frame_id: a string of 4 bytes without its NUL");
}

TEST(MessageDecode, AHugeCountIsRefusedBeforeAnythingIsAllocated) {
  sensor_msgs::msg::JointState m;
  duo::test::Filler(5).fill(m);
  auto bytes = serialize(m);
  // The count of `name` follows the header: stamp (8), frame_id (4 + length, padded to 4).
  const std::size_t frame = 4 + 8;
  std::uint32_t length;
  std::memcpy(&length, &bytes[frame], 4);
  const std::size_t count_at = frame + 4 + (length + 3) / 4 * 4;
  std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(&bytes[count_at], &huge, 4);
  EXPECT_THAT(decode_error("sensor_msgs/msg/JointState", bytes),
              StartsWith("name: a sequence of 4294967280 elements in the"));

  // A sequence past its IDL bound (ControllerStatus.delta_x is double[<=4]) is refused too.
  duo_msgs::msg::ControllerStatus status;
  status.delta_x({1, 2, 3, 4});
  auto s = serialize(status);
  // Its count: a 4 at a 4-aligned body offset, then 1.0 at the next 8-aligned one; make it 5.
  bool found = false;
  for (std::size_t b = 0; !found && b + 4 + 4 + 8 <= s.size() - 4; b += 4) {
    const std::size_t value_at = (b + 4 + 7) / 8 * 8;
    std::uint32_t c;
    double d;
    std::memcpy(&c, &s[4 + b], 4);
    std::memcpy(&d, &s[4 + value_at], 8);
    if (c == 4 && d == 1.0) {
      s[4 + b] = 5;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  EXPECT_THAT(decode_error("duo_msgs/msg/ControllerStatus", s),
              StartsWith("delta_x: a sequence of 5 elements, over its bound of 4"));
}

TEST(MessageDecode, BytesAfterTheLastFieldAreNotThisType) {
  builtin_interfaces::msg::Time t;
  auto bytes = serialize(t);
  bytes.resize(bytes.size() + 3);  // padding to 4, as some writers add: fine
  EXPECT_NO_THROW(decode(*find_schema("builtin_interfaces/msg/Time"), bytes));
  bytes.resize(bytes.size() + 5);
  EXPECT_EQ(decode_error("builtin_interfaces/msg/Time", bytes),
            "8 bytes left after the last field: not a builtin_interfaces/msg/Time?");
}

TEST(MessageDecode, ABoolThatIsNeitherZeroNorOneIsRefused) {
  duo_msgs::srv::SimReset_Response reply;
  reply.ok(true);
  auto bytes = serialize(reply);
  // ok is the first field: the body's first byte.
  ASSERT_EQ(bytes[4], 1);
  bytes[4] = 2;
  EXPECT_EQ(decode_error("duo_msgs::srv::dds_::SimReset_Response_", bytes),
            "ok: a bool of 2, neither 0 nor 1");
}

}  // namespace
}  // namespace duo::message
