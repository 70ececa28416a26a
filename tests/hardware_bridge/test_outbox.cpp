// The lock-free hand-over from the cycle thread to the publishing thread of duo-bridge.

#include <gtest/gtest.h>

#include <thread>

#include "outbox.hpp"

namespace duo::hardware_bridge::app {
namespace {

OutboxItem item_with_angle(double angle) {
  OutboxItem item;
  item.sample = BridgeSample{};
  item.sample->wheels[0].angle = angle;
  return item;
}

TEST(Outbox, DeliversInOrderAcrossThreads) {
  Outbox outbox;
  constexpr int kCount = 20000;  // many times the capacity: the consumer must keep up
  std::vector<double> got;
  std::thread consumer([&] {
    while (auto item = outbox.pop()) got.push_back(item->sample->wheels[0].angle);
  });
  int pushed = 0;
  for (int i = 0; i < kCount; ++i) {
    while (!outbox.push(item_with_angle(i))) std::this_thread::yield();  // test only: retry
    ++pushed;
  }
  outbox.close();
  consumer.join();
  ASSERT_EQ(got.size(), static_cast<std::size_t>(pushed));
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(got[static_cast<std::size_t>(i)], i);
}

TEST(Outbox, DropsAndCountsWhenFullInsteadOfBlocking) {
  Outbox outbox;
  std::size_t accepted = 0;
  for (std::size_t i = 0; i < Outbox::kCapacity + 10; ++i)
    accepted += outbox.push(item_with_angle(1));
  EXPECT_EQ(accepted, Outbox::kCapacity - 1);
  EXPECT_EQ(outbox.dropped(), 11u);
}

TEST(Outbox, CloseWakesAWaitingConsumerAfterTheLastItem) {
  Outbox outbox;
  outbox.push(item_with_angle(7));
  std::optional<OutboxItem> first, second;
  std::thread consumer([&] {
    first = outbox.pop();
    second = outbox.pop();  // blocks until close()
  });
  outbox.close();
  consumer.join();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->sample->wheels[0].angle, 7);
  EXPECT_FALSE(second);
}

}  // namespace
}  // namespace duo::hardware_bridge::app
