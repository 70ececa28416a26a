// QoS trouble is never silent: an incompatible pair and a missed deadline log warnings that
// name the topic, the peer and the policy.
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>

#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::Node;
using duo::services::QosProfile;

class QosEvents : public ::testing::Test {
 protected:
  void SetUp() override {
    sink_ = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(200);
    duo::log::get("dds")->sinks().push_back(sink_);
  }
  void TearDown() override {
    auto& sinks = duo::log::get("dds")->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  bool logged(const std::vector<std::string>& parts) const {
    for (const auto& line : sink_->last_formatted()) {
      bool all = true;
      for (const auto& p : parts) all = all && line.find(p) != std::string::npos;
      if (all) return true;
    }
    return false;
  }
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
};

TEST_F(QosEvents, BestEffortWriterAndReliableReaderWarnNamingTopicPeerAndPolicy) {
  duo::test::DomainLease domain;
  Node writer_node("talker", "/duo/left", domain.id());
  Node reader_node("listener", "/duo/left", domain.id());
  auto pub = writer_node.create_publisher<duo_msgs::msg::WheelTorque>("wheel_torque",
                                                                      QosProfile::sensor());
  auto sub = reader_node.create_subscription<duo_msgs::msg::WheelTorque>("wheel_torque",
                                                                         QosProfile::reliable());
  EXPECT_TRUE(duo::test::wait_until(
      [&] {
        return logged(
            {"incompatible QoS", "rt/duo/left/wheel_torque", "reliability", "/duo/left/talker"});
      },
      10s))
      << "no warning naming topic, policy and the writer's node";
  EXPECT_EQ(sub->publisher_count(), 0u);
}

TEST_F(QosEvents, MissedDeadlineWarnsNamingTheTopic) {
  duo::test::DomainLease domain;
  Node node("watcher", "/duo", domain.id());
  auto pub = node.create_publisher<duo_msgs::msg::Stop>("heartbeat",
                                                        QosProfile::reliable().with_deadline(50ms));
  auto sub = node.create_subscription<duo_msgs::msg::Stop>(
      "heartbeat", QosProfile::reliable().with_deadline(50ms));
  ASSERT_TRUE(pub->wait_for_subscribers(1, 5s));
  pub->publish(duo_msgs::msg::Stop{});  // one sample, then silence: the deadline passes
  EXPECT_TRUE(duo::test::wait_until(
      [&] {
        return logged({"deadline missed", "rt/duo/heartbeat"});
      },
      5s));
}

TEST(QosProfiles, NamedProfilesMatchTheTopicTable) {
  using R = QosProfile::Reliability;
  using D = QosProfile::Durability;
  EXPECT_EQ(QosProfile::by_name("sensor").reliability, R::kBestEffort);
  EXPECT_EQ(QosProfile::by_name("sensor").depth, 1);
  EXPECT_EQ(QosProfile::by_name("reliable").reliability, R::kReliable);
  EXPECT_EQ(QosProfile::by_name("reliable").durability, D::kVolatile);
  EXPECT_EQ(QosProfile::by_name("latched").durability, D::kTransientLocal);
  EXPECT_EQ(QosProfile::by_name("reliable", 10).depth, 10);
  EXPECT_THROW(QosProfile::by_name("fast"), std::invalid_argument);
}

TEST(QosProfiles, LatchedTopicReachesALateSubscriber) {
  duo::test::DomainLease domain;
  Node a("planner", "/duo", domain.id());
  auto pub = a.create_publisher<duo_msgs::msg::MissionState>("mission", QosProfile::latched());
  duo_msgs::msg::MissionState m;
  m.state("executing");
  pub->publish(m);
  Node b("late", "/duo", domain.id());
  auto sub = b.create_subscription<duo_msgs::msg::MissionState>("mission", QosProfile::latched());
  ASSERT_TRUE(duo::test::wait_until([&] { return sub->received() > 0; }, 10s));
  EXPECT_EQ(sub->latest()->state(), "executing");
}

}  // namespace
