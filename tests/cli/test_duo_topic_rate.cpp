// `duo topic hz|bw` as real processes against a publisher of this test process at a known rate,
// each test on its own domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <regex>
#include <thread>

#include "duo/common/rate_loop.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"

namespace {

using duo::services::Node;
using duo::services::QosProfile;
using ::testing::HasSubstr;
using namespace std::chrono_literals;
using Torque = duo_msgs::msg::WheelTorque;

class DuoTopicRateTest : public ::testing::Test {
 protected:
  //! Publishes WheelTorque on /rate_test/torque every `period` until the test ends.
  void publish_every(std::chrono::milliseconds period) {
    node = std::make_unique<Node>("talker", "/rate_test", lease.id());
    pub = node->create_publisher<Torque>("torque", QosProfile::reliable());
    loop = std::make_unique<duo::common::RateLoop>(period);
    thread = std::thread([this] {
      Torque msg;
      loop->run([&](auto) {
        msg.seq(msg.seq() + 1);
        pub->publish(msg);
        return true;
      });
    });
  }
  void TearDown() override {
    if (loop) loop->stop();
    if (thread.joinable()) thread.join();
  }

  duo::test::RunResult duo_cmd(std::vector<std::string> args) {
    std::vector<std::string> argv{duo::test::bin("duo")};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--wait", "1", "--domain", std::to_string(lease.id())});
    return duo::test::run(argv, 30s);
  }

  duo::test::DomainLease lease;
  std::unique_ptr<Node> node;
  std::shared_ptr<duo::services::Publisher<Torque>> pub;
  std::unique_ptr<duo::common::RateLoop> loop;
  std::thread thread;
};

TEST_F(DuoTopicRateTest, HzReportsTheRateOfA50HzPublisherWithin2Percent) {
  publish_every(20ms);
  const auto r = duo_cmd({"topic", "hz", "/rate_test/torque", "--count", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::cout << r.out;
  const std::regex report(
      "average rate: ([0-9.]+)\n\tmin: [0-9.]+s max: [0-9.]+s std dev: [0-9.]+s window: [0-9]+\n");
  std::vector<double> rates;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), report);
       it != std::sregex_iterator(); ++it) {
    rates.push_back(std::stod((*it)[1]));
  }
  ASSERT_EQ(rates.size(), 3u) << r.out;
  EXPECT_NEAR(rates.back(), 50.0, 1.0) << r.out;
}

TEST_F(DuoTopicRateTest, BwReportsTheSerializedSizeOfEachMessage) {
  // 10 Hz of 40-byte samples (4-byte CDR header + 36 bytes of WheelTorque): 400 B/s, in B.
  publish_every(100ms);
  const auto r = duo_cmd({"topic", "bw", "/rate_test/torque", "--count", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::cout << r.out;
  EXPECT_THAT(r.out, HasSubstr("\tMessage size mean: 40.00 B min: 40.00 B max: 40.00 B\n"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("[0-9.]+ B/s from [0-9]+ messages\n"));
}

TEST_F(DuoTopicRateTest, ATopicNotSeenIsTheTopicInfoErrorLine) {
  const auto r = duo_cmd({"topic", "hz", "/rate_test/nothing", "--count", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(duo::test::without_security_off(r.err),
            "error: topic /rate_test/nothing: not seen on domain " + std::to_string(lease.id()) +
                " within 1 s\n");
}

TEST_F(DuoTopicRateTest, AZeroWindowIsRefusedWithExit2) {
  const auto r = duo_cmd({"topic", "bw", "/rate_test/torque", "--window", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--window"));
}

}  // namespace
