// duo topic pub's encoder (cli/message/cdr_writer.*) writes exactly the bytes Fast DDS's own
// generated type support writes, for every type of idl/: at its defaults, filled with the test
// filler (read back through a small decoder of this test), and from hand-written YAML.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "duo/message/cdr_writer.hpp"
#include "duo/message/yaml_reader.hpp"
#include "duo/msgs/all.hpp"
#include "duo/msgs/typesupport.hpp"
#include "every_type.hpp"
#include "message_fill.hpp"

namespace duo::message {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <typename T>
Bytes fast_dds(T message) {
  return duo::test::fast_dds_bytes(std::move(message));
}

template <typename T>
const Schema& schema_of() {
  typename msgs::PubSubTypeOf<T>::type type;
  const Schema* s = find_schema(type.getName());
  EXPECT_NE(s, nullptr) << type.getName();
  return *s;
}

// The inverse of encode(), for this test only (duo topic echo has its own): it reads Fast DDS's
// bytes into a Value by the schema, so every filled type can be re-encoded and compared.
class Decoder {
 public:
  explicit Decoder(const Bytes& b) : b_(b) {}
  Value message(const Schema& s) {
    Fields fields;
    for (const auto& f : s.fields) fields.emplace_back(f.name, field(f));
    return {std::move(fields)};
  }
  bool at_end() const { return pos_ == b_.size(); }

 private:
  Value field(const Field& f) {
    if (f.shape == Field::Shape::kSingle) return element(f);
    const std::size_t n =
        f.shape == Field::Shape::kArray ? f.size : static_cast<std::size_t>(read<std::uint32_t>());
    List list;
    for (std::size_t i = 0; i < n; ++i) list.push_back(element(f));
    return {std::move(list)};
  }
  Value element(const Field& f) {
    if (f.nested) return message(*f.nested);
    switch (*f.primitive) {
      case Primitive::kBool:
        return {read<std::uint8_t>() != 0};
      case Primitive::kByte:
      case Primitive::kChar:
      case Primitive::kUint8:
        return {std::uint64_t{read<std::uint8_t>()}};
      case Primitive::kUint16:
        return {std::uint64_t{read<std::uint16_t>()}};
      case Primitive::kUint32:
        return {std::uint64_t{read<std::uint32_t>()}};
      case Primitive::kUint64:
        return {read<std::uint64_t>()};
      case Primitive::kInt8:
        return {std::int64_t{read<std::int8_t>()}};
      case Primitive::kInt16:
        return {std::int64_t{read<std::int16_t>()}};
      case Primitive::kInt32:
        return {std::int64_t{read<std::int32_t>()}};
      case Primitive::kInt64:
        return {read<std::int64_t>()};
      case Primitive::kFloat32:
        return {double{read<float>()}};
      case Primitive::kFloat64:
        return {read<double>()};
      case Primitive::kString: {
        const auto n = read<std::uint32_t>();
        if (n == 0 || pos_ + n > b_.size()) throw std::runtime_error("bad string");
        std::string s(reinterpret_cast<const char*>(&b_[pos_]), n - 1);
        pos_ += n;
        return {std::move(s)};
      }
    }
    return {};
  }
  template <typename T>
  T read() {
    const std::size_t align = sizeof(T) < 8 ? sizeof(T) : 8;
    while ((pos_ - 4) % align != 0) ++pos_;
    if (pos_ + sizeof(T) > b_.size()) throw std::runtime_error("past the end");
    T x;
    std::memcpy(&x, &b_[pos_], sizeof(T));
    pos_ += sizeof(T);
    return x;
  }
  const Bytes& b_;
  std::size_t pos_{4};
};

template <typename T>
class EncodeEveryType : public ::testing::Test {};
TYPED_TEST_SUITE(EncodeEveryType, duo::test::EveryMessageType);

TYPED_TEST(EncodeEveryType, DefaultsAreFastDdsBytesOfADefaultMessage) {
  const Schema& schema = schema_of<TypeParam>();
  const Bytes expected = fast_dds(TypeParam{});
  EXPECT_EQ(encode(schema, default_value(schema)), expected);
  ASSERT_GE(expected.size(), 4u);
  EXPECT_EQ(Bytes(expected.begin(), expected.begin() + 4), (Bytes{0x00, 0x01, 0x00, 0x00}));
}

TYPED_TEST(EncodeEveryType, AFilledMessageReEncodesToFastDdsBytes) {
  const Schema& schema = schema_of<TypeParam>();
  TypeParam filled;
  test::Filler(5).fill(filled);
  const Bytes expected = fast_dds(filled);
  Decoder decoder(expected);
  const Value value = decoder.message(schema);
  // Fast DDS 2.9 pads nothing after the last field: the payload ends where it does.
  EXPECT_TRUE(decoder.at_end());
  EXPECT_EQ(encode(schema, value), expected);
}

TEST(Encode, TheTailIsNotPaddedToFourAsFastDds29WritesIt) {
  // Stop: Time (8 bytes), who (4 + 1: the NUL), why (3 bytes of padding, 4 + 1), engage (1),
  // robot (2 of padding, 4 + 1): a 29-byte body, and the payload's length says 4 + 29.
  const Bytes expected = fast_dds(duo_msgs::msg::Stop{});
  EXPECT_EQ(expected.size(), 33u);
  EXPECT_EQ(
      encode(schema_of<duo_msgs::msg::Stop>(), default_value(schema_of<duo_msgs::msg::Stop>())),
      expected);
}

Bytes from_yaml(const char* type, const char* yaml) {
  const Schema* s = find_message_type(type);
  EXPECT_NE(s, nullptr) << type;
  return encode(*s, read_message(*s, yaml).make(1, 0, 0));
}

TEST(EncodeFromYaml, WheelTorque) {
  duo_msgs::msg::WheelTorque m;
  m.stamp().sec(12);
  m.stamp().nanosec(34);
  m.left(0.25);
  m.right(-1.5);
  m.seq(7);
  EXPECT_EQ(from_yaml("duo_msgs/WheelTorque",
                      "{stamp: {sec: 12, nanosec: 34}, left: 0.25, right: -1.5, seq: 7}"),
            fast_dds(m));
}

TEST(EncodeFromYaml, PoseStampedWithAFrameAndDefaultsElsewhere) {
  geometry_msgs::msg::PoseStamped m;
  m.header().frame_id("map");
  m.pose().position().x(1.5);
  m.pose().orientation().w(1.0);
  EXPECT_EQ(from_yaml("geometry_msgs/msg/PoseStamped",
                      "header: {frame_id: map}\npose:\n  position: {x: 1.5}\n  orientation:\n"
                      "    w: 1"),
            fast_dds(m));
}

TEST(EncodeFromYaml, JointStateSequencesOfStringsAndDoubles) {
  sensor_msgs::msg::JointState m;
  m.name() = {"wheel_left_joint", "r"};
  m.position() = {1.0, -2.5};
  m.effort() = {0.125};
  EXPECT_EQ(from_yaml("sensor_msgs::msg::dds_::JointState_",
                      "{name: [wheel_left_joint, r], position: [1, -2.5], effort: [0.125]}"),
            fast_dds(m));
}

TEST(EncodeFromYaml, OdometryWithItsCovarianceArray) {
  nav_msgs::msg::Odometry m;
  m.child_frame_id("base_footprint");
  std::string covariance = "[";
  for (int i = 0; i < 36; ++i) {
    m.pose().covariance()[i] = i * 0.5;
    covariance += (i ? ", " : "") + std::to_string(i * 0.5);
  }
  covariance += "]";
  m.twist().twist().angular().z(0.3);
  const std::string yaml = "{child_frame_id: base_footprint, pose: {covariance: " + covariance +
                           "}, twist: {twist: {angular: {z: 0.3}}}}";
  EXPECT_EQ(from_yaml("nav_msgs/msg/Odometry", yaml.c_str()), fast_dds(m));
}

TEST(EncodeFromYaml, ControllerStatusWithItsBoundedSequenceAndABool) {
  duo_msgs::msg::ControllerStatus m;
  m.robot("left");
  m.plan_id(3);
  m.saturated(true);
  m.loop().period_max(0.02);
  m.delta_x({1.0, 2.0, 3.0, 4.0});
  m.net_length(1.2);
  EXPECT_EQ(from_yaml("duo_msgs/msg/ControllerStatus",
                      "{robot: left, plan_id: 3, saturated: true, loop: {period_max: 0.02}, "
                      "delta_x: [1, 2, 3, 4], net_length: 1.2}"),
            fast_dds(m));
}

TEST(EncodeFromYaml, OccupancyGridInt8Data) {
  nav_msgs::msg::OccupancyGrid m;
  m.info().width(3);
  m.info().height(1);
  m.info().resolution(0.05f);
  m.data() = {-1, 0, 100};
  EXPECT_EQ(from_yaml("nav_msgs/OccupancyGrid",
                      "{info: {width: 3, height: 1, resolution: 0.05}, data: [-1, 0, 100]}"),
            fast_dds(m));
}

TEST(Encode, RefusesABoundedSequenceOverItsBoundAndAnArrayOffItsLength) {
  const Schema& status = *find_schema("duo_msgs/msg/ControllerStatus");
  Value v = default_value(status);
  v.field("delta_x")->list().assign(5, Value{1.0});
  EXPECT_THROW(
      {
        try {
          encode(status, v);
        } catch (const EncodeError& e) {
          EXPECT_STREQ(e.what(), "delta_x: 5 elements, at most 4");
          throw;
        }
      },
      EncodeError);
  const Schema& odom = *find_schema("nav_msgs/msg/Odometry");
  Value o = default_value(odom);
  o.field("pose")->field("covariance")->list().pop_back();
  EXPECT_THROW(encode(odom, o), EncodeError);
}

}  // namespace
}  // namespace duo::message
