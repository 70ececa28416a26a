// `duo topic echo` and `duo topic delay` as real processes against publishers of this test
// process, each test on its own domain: every type of idl/ round trips (its text is what the
// printer makes of the same message serialized here), hand-written texts for two types, the
// options, a latched /duo/plan, a type that is not ours and a sample that does not decode (from a
// raw Fast DDS writer of the test), and delay with stamps a known age in the past.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <memory>
#include <regex>
#include <thread>

#include "duo/common/rate_loop.hpp"
#include "duo/message/cdr_reader.hpp"
#include "duo/message/printer.hpp"
#include "duo/msgs/typesupport.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"
#include "every_type.hpp"
#include "message_fill.hpp"

namespace {

using duo::services::Node;
using duo::services::QosProfile;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

//! `wait`: discovery's window [s]; a loaded machine may take more than 1 s to find a participant
//! that is not ours (its announcements are Fast DDS's defaults).
duo::test::RunResult duo_cmd(int domain, std::vector<std::string> args, const char* wait = "1") {
  std::vector<std::string> argv{duo::test::bin("duo")};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--wait", wait, "--domain", std::to_string(domain)});
  return duo::test::run(argv, 60s);
}

using duo::test::dds_type_name;

template <typename T>
std::vector<std::uint8_t> serialize(T& m) {
  return duo::test::fast_dds_bytes(m);
}

template <typename T>
class EchoEveryType : public ::testing::Test {};
TYPED_TEST_SUITE(EchoEveryType, duo::test::EveryMessageType);

// Latched, so the one message is there when echo's reader matches.
TYPED_TEST(EchoEveryType, OnceIsThePrintersTextOfThePublishedMessage) {
  using T = TypeParam;
  duo::test::DomainLease domain;
  Node node("talker", "/echo_test", domain.id());
  auto pub = node.template create_publisher<T>("every", QosProfile::latched());
  T m;
  duo::test::Filler(23).fill(m);
  ASSERT_TRUE(pub->publish(m));

  const auto* schema = duo::message::find_schema(dds_type_name<T>());
  ASSERT_NE(schema, nullptr);
  duo::message::FieldPath whole;
  whole.schema = schema;
  const std::string expected =
      duo::message::echo_text(duo::message::decode(*schema, serialize(m)), whole, false, {});

  const auto r = duo_cmd(domain.id(), {"topic", "echo", "/echo_test/every", "--once"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(duo::test::without_security_off(r.err), "");
}

class DuoTopicEchoTest : public ::testing::Test {
 protected:
  //! Publishes `m` on /echo_test/`topic` every 50 ms (reliable, volatile) until the test ends;
  //! `before` runs on each message first.
  template <typename T>
  void publish_every(const std::string& topic, T m, std::function<void(T&)> before = {}) {
    auto pub = node.create_publisher<T>(topic, QosProfile::reliable());
    loop = std::make_unique<duo::common::RateLoop>(50ms);
    thread = std::thread([this, pub, m, before]() mutable {
      loop->run([&](auto) {
        if (before) before(m);
        pub->publish(m);
        return true;
      });
    });
  }
  void TearDown() override {
    if (loop) loop->stop();
    if (thread.joinable()) thread.join();
  }
  duo::test::RunResult duo(std::vector<std::string> args) { return duo_cmd(lease.id(), args); }

  duo::test::DomainLease lease;
  Node node{"talker", "/echo_test", lease.id()};
  std::unique_ptr<duo::common::RateLoop> loop;
  std::thread thread;
};

geometry_msgs::msg::PoseStamped pose_stamped() {
  geometry_msgs::msg::PoseStamped m;
  m.header().stamp().sec(1766554800);
  m.header().stamp().nanosec(500000000);
  m.header().frame_id("map");
  m.pose().position().x(1.5);
  m.pose().position().y(-0.25);
  m.pose().position().z(1e-9);
  m.pose().orientation().w(1.0);
  return m;
}

TEST_F(DuoTopicEchoTest, PoseStampedPrintsAsRos2TopicEcho) {
  publish_every("pose", pose_stamped());
  const auto r = duo({"topic", "echo", "/echo_test/pose", "--once"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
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
            "    w: 1.0\n"
            "---\n");
}

duo_msgs::msg::WheelTorque wheel_torque() {
  duo_msgs::msg::WheelTorque m;
  m.stamp().sec(12);
  m.stamp().nanosec(34);
  m.left(0.1);
  m.right(-2.0);
  m.seq(7);
  m.pose_stamp().sec(11);
  return m;
}

TEST_F(DuoTopicEchoTest, WheelTorquePrintsAsRos2TopicEchoAndAsCsv) {
  publish_every("torque", wheel_torque());
  const auto r = duo({"topic", "echo", "torque", "--once"});  // relative: from the root
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("topic /torque: not seen"));

  const auto yaml = duo({"topic", "echo", "/echo_test/torque", "--once"});
  ASSERT_EQ(yaml.exit_code, 0) << yaml.err;
  EXPECT_EQ(yaml.out,
            "stamp:\n"
            "  sec: 12\n"
            "  nanosec: 34\n"
            "left: 0.1\n"
            "right: -2.0\n"
            "seq: 7\n"
            "pose_stamp:\n"
            "  sec: 11\n"
            "  nanosec: 0\n"
            "---\n");
  const auto csv = duo({"topic", "echo", "/echo_test/torque", "--once", "--csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out, "12,34,0.1,-2.0,7,11,0\n");
}

TEST_F(DuoTopicEchoTest, FieldPrintsOnlyThatSubValue) {
  publish_every("pose", pose_stamped());
  const auto message =
      duo({"topic", "echo", "/echo_test/pose", "--once", "--field", "pose.position"});
  ASSERT_EQ(message.exit_code, 0) << message.err;
  EXPECT_EQ(message.out, "x: 1.5\ny: -0.25\nz: 1.0e-09\n---\n");
  const auto value =
      duo({"topic", "echo", "/echo_test/pose", "--once", "--field", "header.frame_id"});
  ASSERT_EQ(value.exit_code, 0) << value.err;
  EXPECT_EQ(value.out, "map\n---\n");
}

TEST_F(DuoTopicEchoTest, AFieldNotInTheTypeIsRefusedUpFrontWithExit2) {
  publish_every("pose", pose_stamped());
  const auto r = duo({"topic", "echo", "/echo_test/pose", "--field", "pose.nothing"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(duo::test::without_security_off(r.err),
            "error: --field pose.nothing: geometry_msgs/msg/Pose (pose) has no field 'nothing'; "
            "its fields: position, orientation\n");
}

TEST_F(DuoTopicEchoTest, NoArrPrintsArraysAsTheirTypeAndLength) {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id("odom");
  publish_every("odom", odom);
  const auto r = duo({"topic", "echo", "/echo_test/odom", "--once", "--no-arr"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("  frame_id: odom\nchild_frame_id: ''\n"));
  EXPECT_THAT(r.out, HasSubstr("    w: 0.0\n  covariance: '<array type: double[36]>'\ntwist:\n"));
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '<'), 2) << r.out;
}

TEST_F(DuoTopicEchoTest, WithoutOnceItPrintsMessageAfterMessageUntilCtrlC) {
  publish_every<duo_msgs::msg::WheelTorque>("torque", wheel_torque(),
                                            [](auto& m) { m.seq(m.seq() + 1); });
  duo::test::Process echo({duo::test::bin("duo"), "topic", "echo", "/echo_test/torque", "--field",
                           "seq", "--wait", "1", "--domain", std::to_string(lease.id())});
  auto lines = [&] {
    const std::string out = echo.out();
    return std::count(out.begin(), out.end(), '-') / 3;
  };
  ASSERT_TRUE(duo::test::wait_until([&] { return lines() >= 4; }, 30s)) << echo.err();
  echo.signal(SIGINT);
  EXPECT_EQ(echo.wait(10s), 0) << echo.err();
  const std::string out = echo.out();
  const std::regex line("([0-9]+)\n---\n");
  std::vector<long> seqs;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator();
       ++it) {
    seqs.push_back(std::stol((*it)[1]));
  }
  ASSERT_GE(seqs.size(), 4u) << out;
  // In order, each once (the writer keeps only its last sample, so a slow reader may miss one).
  for (std::size_t i = 1; i < seqs.size(); ++i) EXPECT_GT(seqs[i], seqs[i - 1]) << out;
}

TEST_F(DuoTopicEchoTest, AReliableAndABestEffortWriterAreBothHeardBestEffort) {
  // seq 1 from a best-effort writer, 2 from a reliable one: a reliable reader would hear only 2.
  auto best_effort =
      node.create_publisher<duo_msgs::msg::WheelTorque>("mixed", QosProfile::sensor());
  auto m = wheel_torque();
  m.seq(2);
  publish_every("mixed", m);
  m.seq(1);
  duo::test::Process echo({duo::test::bin("duo"), "topic", "echo", "/echo_test/mixed", "--field",
                           "seq", "--wait", "1", "--domain", std::to_string(lease.id())});
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        best_effort->publish(m);
        const std::string out = echo.out();
        return out.find("1\n---\n") != std::string::npos &&
               out.find("2\n---\n") != std::string::npos;
      },
      30s, 50ms))
      << echo.out() << echo.err();
  echo.signal(SIGINT);
  EXPECT_EQ(echo.wait(10s), 0);
  EXPECT_THAT(echo.err(), HasSubstr("Some, but not all, publishers are offering reliable"));
}

TEST_F(DuoTopicEchoTest, TheLatchedPlanArrivesToALateEcho) {
  auto pub = node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan", QosProfile::latched());
  duo_msgs::msg::DuoPlan plan;
  plan.plan_id(42);
  plan.scenario("lab-8");
  plan.left().resize(2);
  ASSERT_TRUE(pub->publish(plan));
  const auto r = duo({"topic", "echo", "/duo/plan", "--once", "--no-arr"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("plan_id: 42\nscenario: lab-8\n"));
  EXPECT_THAT(
      r.out, HasSubstr("left: '<sequence type: duo_msgs/msg/TrajectoryPoint[100000], length: 2>'"));
}

// A Fast DDS writer of any type name and bytes, as another program (or DDS vendor) would be.
class RawWriter {
 public:
  RawWriter(int domain, const std::string& topic, const std::string& type) {
    namespace dds = eprosima::fastdds::dds;
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, dds::PARTICIPANT_QOS_DEFAULT);
    dds::TypeSupport support(new Type(type));
    support.register_type(participant_);
    topic_ = participant_->create_topic(topic, type, dds::TOPIC_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 10;
    writer_ = publisher_->create_datawriter(topic_, qos);
  }
  ~RawWriter() {
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }
  bool write(std::vector<std::uint8_t> bytes) { return writer_->write(&bytes); }

 private:
  class Type : public eprosima::fastdds::dds::TopicDataType {
   public:
    explicit Type(const std::string& name) {
      setName(name.c_str());
      m_typeSize = 4096;
      m_isGetKeyDefined = false;
    }
    bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* p) override {
      const auto& b = *static_cast<std::vector<std::uint8_t>*>(data);
      std::copy(b.begin(), b.end(), p->data);
      p->length = static_cast<std::uint32_t>(b.size());
      return true;
    }
    bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override {
      return false;
    }
    std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
      return [data] {
        return static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size());
      };
    }
    void* createData() override { return new std::vector<std::uint8_t>(); }
    void deleteData(void* d) override { delete static_cast<std::vector<std::uint8_t>*>(d); }
    bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
  };
  eprosima::fastdds::dds::DomainParticipant* participant_{nullptr};
  eprosima::fastdds::dds::Topic* topic_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
};

TEST(DuoTopicEchoRaw, ATypeNotOursPrintsItsNameAndSizePerSample) {
  duo::test::DomainLease domain;
  RawWriter writer(domain.id(), "rt/chatter", "std_msgs::msg::dds_::String_");
  // std_msgs/String "hello world": header, length 12, the text and its NUL.
  std::vector<std::uint8_t> hello = {0, 1, 0, 0, 12, 0, 0, 0};
  for (char c : std::string("hello world")) hello.push_back(static_cast<std::uint8_t>(c));
  hello.push_back(0);
  ASSERT_TRUE(writer.write(hello));
  const auto r = duo_cmd(domain.id(), {"topic", "echo", "/chatter", "--once"}, "3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "<std_msgs::msg::dds_::String_: not one of our types, 20 bytes>\n");
  const auto field = duo_cmd(domain.id(), {"topic", "echo", "/chatter", "--field", "data"}, "3");
  EXPECT_EQ(field.exit_code, 2);
  EXPECT_EQ(duo::test::without_security_off(field.err),
            "error: --field data: std_msgs::msg::dds_::String_ is not one of our types\n");
}

TEST(DuoTopicEchoRaw, ASampleThatDoesNotDecodeIsSaidAndEchoGoesOn) {
  duo::test::DomainLease domain;
  RawWriter writer(domain.id(), "rt/echo_test/torque", dds_type_name<duo_msgs::msg::WheelTorque>());
  ASSERT_TRUE(writer.write({0, 1, 0, 0, 1, 0, 0, 0}));  // cut inside stamp.nanosec
  auto good = wheel_torque();
  ASSERT_TRUE(writer.write(serialize(good)));
  const auto r =
      duo_cmd(domain.id(), {"topic", "echo", "/echo_test/torque", "--once", "--csv"}, "3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "12,34,0.1,-2.0,7,11,0\n");
  EXPECT_THAT(r.err,
              HasSubstr("error: a sample of 8 bytes is not a valid duo_msgs/msg/WheelTorque: "
                        "stamp.nanosec: the sample ends at byte 4"));
}

double average_delay(const std::string& out) {
  const std::regex report(
      "average delay: (-?[0-9.]+)\n\tmin: -?[0-9.]+s max: -?[0-9.]+s std dev: [0-9.]+s window: "
      "[0-9]+\n");
  std::smatch m;
  std::string last;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), report); it != std::sregex_iterator();
       ++it) {
    last = (*it)[1];
  }
  return last.empty() ? -1 : std::stod(last);
}

TEST_F(DuoTopicEchoTest, DelayOfStampsHalfASecondOldIsHalfASecond) {
  publish_every<duo_msgs::msg::WheelTorque>("torque", {}, [](auto& m) {
    m.stamp(duo::services::to_stamp(std::chrono::system_clock::now() - 500ms));
  });
  const auto r = duo({"topic", "delay", "/echo_test/torque", "--count", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::cout << r.out;
  // A tolerance for a loaded machine's scheduling, not a measure of speed.
  EXPECT_NEAR(average_delay(r.out), 0.5, 0.1) << r.out;
}

TEST_F(DuoTopicEchoTest, DelayReadsTheHeaderStamp) {
  publish_every<geometry_msgs::msg::PoseStamped>("pose", {}, [](auto& m) {
    m.header().stamp(duo::services::to_stamp(std::chrono::system_clock::now() - 2s));
  });
  const auto r = duo({"topic", "delay", "/echo_test/pose", "--count", "1", "--window", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(average_delay(r.out), 2.0, 0.1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("window: 5\n"));
}

TEST_F(DuoTopicEchoTest, DelayRefusesATypeWithoutAStamp) {
  publish_every("cancel", duo_msgs::msg::PlanCancel{});
  const auto r = duo({"topic", "delay", "/echo_test/cancel"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(duo::test::without_security_off(r.err),
            "error: topic /echo_test/cancel: duo_msgs/msg/PlanCancel has no header.stamp and no "
            "stamp\n");
}

}  // namespace
