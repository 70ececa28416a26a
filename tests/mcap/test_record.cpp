// `duo record` writes what it hears to an MCAP file that independent readers open: npm's
// @mcap/core lists every channel (and checks the file's CRCs and summary) and Foxglove's ROS 2
// CDR decoder, given each channel's ros2msg schema, decodes every message (check_mcap.mjs).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"
#include "record/topic_recorder.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::Node;
using duo::services::QosProfile;
using duo::test::Process;
namespace fs = std::filesystem;

class Record : public ::testing::Test {
 protected:
  fs::path dir_ =
      fs::temp_directory_path() / ("duo_record_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
};

//! Runs check_mcap.mjs on `file`: its JSON, or a failure with what it said.
nlohmann::json read_with_npm_readers(const fs::path& file) {
  const auto r = duo::test::run({DUO_NODE, DUO_MCAP_CHECK, file.string()}, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(r.out);
}

//! The count of `duo record`'s last live line ("recording: N message(s) on K topic(s)").
std::uint64_t live_count(const std::string& out) {
  const std::string tag = "recording: ";
  const auto at = out.rfind(tag);
  if (at == std::string::npos) return 0;
  return std::stoull(out.substr(at + tag.size()));
}

TEST_F(Record, EveryChannelListedAndEveryMessageDecodedByIndependentReaders) {
  duo::test::DomainLease domain;
  Node node("mcap_test_pub", "/", domain.id());
  // Three kinds of writer: reliable, best effort and latched (published before the recorder
  // starts: a transient-local reader still gets it).
  auto status = node.create_publisher<duo_msgs::msg::ControllerStatus>("/mcap_test/status",
                                                                       QosProfile::reliable(50));
  auto odom =
      node.create_publisher<nav_msgs::msg::Odometry>("/mcap_test/odom", QosProfile::sensor(50));
  auto plan =
      node.create_publisher<duo_msgs::msg::DuoPlan>("/mcap_test/plan", QosProfile::latched());
  duo_msgs::msg::DuoPlan p;
  p.plan_id(42);
  p.scenario("open-3");
  p.left().resize(100);
  p.left()[99].x(2.5);
  ASSERT_TRUE(plan->publish(p));

  const fs::path file = dir_ / "rec.mcap";
  Process rec({duo::test::bin("duo"), "record", "/mcap_test/status", "/mcap_test/odom",
               "/mcap_test/plan", "/mcap_test/never", "--out", file.string(), "--domain",
               std::to_string(domain.id())});
  ASSERT_TRUE(status->wait_for_subscribers(1, 20s)) << rec.err();
  ASSERT_TRUE(odom->wait_for_subscribers(1, 20s)) << rec.err();
  ASSERT_TRUE(plan->wait_for_subscribers(1, 20s)) << rec.err();

  constexpr int kCount = 20;
  for (int i = 0; i < kCount; ++i) {
    duo_msgs::msg::ControllerStatus s;
    s.robot("left");
    s.state("tracking");
    s.plan_id(static_cast<std::uint32_t>(i));
    s.delta_x({1.0, 2.0, 3.0, 4.0});
    ASSERT_TRUE(status->publish(s));
  }
  // Acknowledged: the recorder has taken them (its handler runs as a sample arrives, before
  // the acknowledgment), so its live count is 21 with the plan.
  ASSERT_TRUE(status->wait_for_acknowledgments(10s));
  ASSERT_TRUE(plan->wait_for_acknowledgments(10s));
  // Odometry is best effort: what a reader gets before it has matched the writer is lost for
  // good, so it is published as a sensor would, at 50 Hz, until the live count shows some.
  nav_msgs::msg::Odometry o;
  o.header().frame_id("odom");
  o.pose().pose().position().x(1.5);
  o.pose().covariance()[35] = 0.25;
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        odom->publish(o);
        return live_count(rec.out()) > kCount + 1;
      },
      20s, 20ms))
      << rec.out();
  rec.signal(SIGINT);
  ASSERT_EQ(rec.wait(20s), std::optional<int>(0)) << rec.err();
  EXPECT_NE(rec.out().find("/mcap_test/plan  [duo_msgs/msg/DuoPlan]  1 message(s)"),
            std::string::npos)
      << rec.out();
  EXPECT_NE(rec.out().find("/mcap_test/status  [duo_msgs/msg/ControllerStatus]  20 message(s)"),
            std::string::npos)
      << rec.out();
  EXPECT_NE(rec.err().find("/mcap_test/never: no writer of it appeared"), std::string::npos)
      << rec.err();

  const auto j = read_with_npm_readers(file);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["profile"], "ros2");
  ASSERT_EQ(j["channels"].size(), 3U) << j.dump(1);
  EXPECT_EQ(j["decoded"], j["messages"]);

  const auto& st = j["channels"]["/mcap_test/status"];
  EXPECT_EQ(st["schema"], "duo_msgs/msg/ControllerStatus");
  EXPECT_EQ(st["messages"], kCount);
  EXPECT_EQ(st["first"]["robot"], "left");
  EXPECT_EQ(st["first"]["plan_id"], 0);
  EXPECT_EQ(st["first"]["delta_x"], nlohmann::json::array({1.0, 2.0, 3.0, 4.0}));

  const auto& od = j["channels"]["/mcap_test/odom"];
  EXPECT_EQ(od["schema"], "nav_msgs/msg/Odometry");
  EXPECT_GE(od["messages"], 1);
  EXPECT_EQ(od["first"]["header"]["frame_id"], "odom");
  EXPECT_EQ(od["first"]["pose"]["pose"]["position"]["x"], 1.5);
  EXPECT_EQ(od["first"]["pose"]["covariance"][35], 0.25);

  const auto& pl = j["channels"]["/mcap_test/plan"];
  EXPECT_EQ(pl["messages"], 1);
  EXPECT_EQ(pl["first"]["plan_id"], 42);
  EXPECT_EQ(pl["first"]["scenario"], "open-3");
  ASSERT_EQ(pl["first"]["left"].size(), 100U);
  EXPECT_EQ(pl["first"]["left"][99]["x"], 2.5);
}

TEST_F(Record, WithNoTopicsNamedTheRecorderTakesEveryTopicAsItAppears) {
  duo::test::DomainLease domain;
  Node recording("mcap_test_recorder", "/", domain.id());
  const fs::path file = dir_ / "all.mcap";
  duo::cli::TopicRecorder recorder(recording, file);
  EXPECT_EQ(recorder.file(), file);
  // Writers that appear after the recorder started, on another node, and one on the
  // recording node itself (as `duo mission run` publishes /duo/plan and records it).
  Node other("mcap_test_other", "/duo", domain.id());
  auto a = other.create_publisher<duo_msgs::msg::Stop>("stop_test", QosProfile::latched());
  auto b = recording.create_publisher<geometry_msgs::msg::PoseStamped>("/mcap_test/pose",
                                                                       QosProfile::reliable(20));
  ASSERT_TRUE(a->wait_for_subscribers(1, 20s));
  ASSERT_TRUE(b->wait_for_subscribers(1, 20s));
  duo_msgs::msg::Stop stop;
  stop.engage(true);
  ASSERT_TRUE(a->publish(stop));
  for (int i = 0; i < 5; ++i) {
    geometry_msgs::msg::PoseStamped pose;
    pose.pose().position().y(static_cast<double>(i));
    ASSERT_TRUE(b->publish(pose));
  }
  ASSERT_TRUE(duo::test::wait_until([&] { return recorder.messages() == 6; }, 20s))
      << recorder.messages();
  recorder.close();
  recorder.close();  // idempotent
  EXPECT_TRUE(recorder.missing().empty());
  const auto topics = recorder.recorded();
  ASSERT_EQ(topics.size(), 2U);

  const auto j = read_with_npm_readers(file);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["messages"], 6);
  EXPECT_EQ(j["decoded"], 6);
  EXPECT_EQ(j["channels"]["/duo/stop_test"]["schema"], "duo_msgs/msg/Stop");
  EXPECT_EQ(j["channels"]["/duo/stop_test"]["first"]["engage"], true);
  EXPECT_EQ(j["channels"]["/mcap_test/pose"]["messages"], 5);
  EXPECT_EQ(j["channels"]["/mcap_test/pose"]["first"]["pose"]["position"]["y"], 0.0);
}

TEST_F(Record, RefusesAnOutputItCannotWrite) {
  const auto r = duo::test::run(
      {duo::test::bin("duo"), "record", "/a", "--out", (dir_ / "no_such_dir" / "a.mcap").string()},
      30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no_such_dir"), std::string::npos) << r.err;
}

TEST_F(Record, RefusesNoTopicAndABadTopicName) {
  const auto none =
      duo::test::run({duo::test::bin("duo"), "record", "--out", (dir_ / "a.mcap").string()}, 30s);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  const auto bad = duo::test::run(
      {duo::test::bin("duo"), "record", "/bad name", "--out", (dir_ / "a.mcap").string()}, 30s);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("invalid ROS name"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "a.mcap"));
}

}  // namespace
