// A raw subscription hands over each sample's bytes exactly as the writer serialised them
// (encapsulation header included) with the writer's timestamp, for a type named only by its
// DDS name; and it lives beside typed endpoints of the same type on the same node.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <vector>

#include "duo/msgs/typesupport.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::Node;
using duo::services::QosProfile;
using duo::services::RawMessage;

template <typename T>
std::vector<std::uint8_t> serialized(T message) {
  typename duo::msgs::PubSubTypeOf<T>::type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  EXPECT_TRUE(type.serialize(&message, &payload));
  return {payload.data, payload.data + payload.length};
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Received {
  std::mutex mutex;
  std::vector<std::vector<std::uint8_t>> bytes;
  std::vector<std::int64_t> times;
  void add(const RawMessage& m) {
    std::lock_guard lock(mutex);
    bytes.emplace_back(m.cdr.begin(), m.cdr.end());
    times.push_back(m.source_time_ns);
  }
  std::size_t size() {
    std::lock_guard lock(mutex);
    return bytes.size();
  }
};

TEST(RawSubscription, DeliversTheWireBytesAndSourceTimeBesideATypedReader) {
  duo::test::DomainLease domain;
  Node writer_node("raw_test_writer", "/", domain.id());
  Node reader_node("raw_test_reader", "/", domain.id());
  auto pub = writer_node.create_publisher<duo_msgs::msg::ControllerStatus>(
      "/raw_test/status", QosProfile::reliable(10));
  // The reading node also has a typed reader of the same type: both must work.
  auto typed = reader_node.create_subscription<duo_msgs::msg::ControllerStatus>(
      "/raw_test/status", QosProfile::reliable(10));
  Received got;
  auto raw = reader_node.create_raw_subscription(
      "/raw_test/status", "duo_msgs::msg::dds_::ControllerStatus_", QosProfile::reliable(10),
      [&](const RawMessage& m) { got.add(m); });
  EXPECT_EQ(raw->topic(), "/raw_test/status");
  ASSERT_TRUE(pub->wait_for_subscribers(2, 10s));

  duo_msgs::msg::ControllerStatus status;
  status.robot("left");
  status.state("tracking");
  status.plan_id(42);
  status.delta_x({1.0, 2.0, 3.0, 4.0});
  const std::int64_t before = now_ns();
  pub->publish(status);
  ASSERT_TRUE(duo::test::wait_until([&] { return got.size() == 1 && typed->received() == 1; }, 10s))
      << got.size() << " raw, " << typed->received() << " typed";
  const std::int64_t after = now_ns();
  std::lock_guard lock(got.mutex);
  EXPECT_EQ(got.bytes[0], serialized(status));
  EXPECT_EQ(got.bytes[0][1], 0x01);  // CDR little-endian encapsulation
  EXPECT_GE(got.times[0], before);
  EXPECT_LE(got.times[0], after);
  EXPECT_EQ(typed->latest()->plan_id(), 42U);
  EXPECT_EQ(raw->received(), 1U);
}

TEST(RawSubscription, ALargeSampleArrivesWhole) {
  duo::test::DomainLease domain;
  Node writer_node("raw_test_writer", "/", domain.id());
  Node reader_node("raw_test_reader", "/", domain.id());
  auto pub =
      writer_node.create_publisher<duo_msgs::msg::DuoPlan>("/raw_test/plan", QosProfile::latched());
  Received got;
  auto raw = reader_node.create_raw_subscription("/raw_test/plan", "duo_msgs::msg::dds_::DuoPlan_",
                                                 QosProfile::latched(),
                                                 [&](const RawMessage& m) { got.add(m); });
  duo_msgs::msg::DuoPlan plan;
  plan.plan_id(7);
  plan.left().resize(5000);  // ~ 0.5 MB: many fragments, far over the reader's first buffer
  plan.right().resize(5000);
  for (std::size_t i = 0; i < plan.left().size(); ++i) plan.left()[i].x(static_cast<double>(i));
  pub->publish(plan);  // latched: the reader gets it whenever it matches
  ASSERT_TRUE(duo::test::wait_until([&] { return got.size() == 1; }, 15s));
  std::lock_guard lock(got.mutex);
  const auto expected = serialized(plan);
  EXPECT_GT(expected.size(), 100000U);
  EXPECT_EQ(got.bytes[0], expected);
}

TEST(RawPublisher, ItsBytesReachATypedReaderBesideATypedWriterOfTheType) {
  duo::test::DomainLease domain;
  Node writer_node("raw_test_writer", "/", domain.id());
  Node reader_node("raw_test_reader", "/", domain.id());
  // The writing node also has a typed writer of the same type: both must work.
  auto typed_pub = writer_node.create_publisher<duo_msgs::msg::WheelTorque>(
      "/raw_test/typed", QosProfile::reliable(10));
  auto raw = writer_node.create_raw_publisher(
      "/raw_test/torque", "duo_msgs::msg::dds_::WheelTorque_", QosProfile::reliable(10));
  EXPECT_EQ(raw->topic(), "/raw_test/torque");
  auto sub = reader_node.create_subscription<duo_msgs::msg::WheelTorque>("/raw_test/torque",
                                                                         QosProfile::reliable(10));
  ASSERT_TRUE(raw->wait_for_subscribers(1, 10s));
  duo_msgs::msg::WheelTorque torque;
  torque.left(0.5);
  torque.seq(12);
  ASSERT_TRUE(raw->write(serialized(torque)));
  ASSERT_TRUE(duo::test::wait_until([&] { return sub->received() == 1; }, 10s));
  EXPECT_EQ(*sub->latest(), torque);
  EXPECT_TRUE(raw->wait_for_acknowledgments(5s));
}

}  // namespace
