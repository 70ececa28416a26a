// The thread a ServiceServer runs its handler on (services/request_worker.hpp): order, stop,
// a task that throws, and a task that destroys its own worker.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "duo/services/request_worker.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::detail::RequestWorker;

TEST(ServiceWorker, RunsTasksInTheOrderPostedOnAThreadOfItsOwn) {
  std::mutex mutex;
  std::vector<int> order;
  std::vector<std::thread::id> threads;
  RequestWorker worker("/test");
  for (int i = 0; i < 50; ++i) {
    worker.post([&, i] {
      std::lock_guard lock(mutex);
      order.push_back(i);
      threads.push_back(std::this_thread::get_id());
    });
  }
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        std::lock_guard lock(mutex);
        return order.size() == 50;
      },
      10s));
  std::lock_guard lock(mutex);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
  for (const auto& id : threads) {
    EXPECT_EQ(id, threads.front());
    EXPECT_NE(id, std::this_thread::get_id());
  }
}

TEST(ServiceWorker, StopWaitsForTheRunningTaskAndDropsTheQueuedOnes) {
  std::atomic<bool> started{false}, release{false}, first_done{false}, second_ran{false};
  RequestWorker worker("/test");
  worker.post([&] {
    started = true;
    duo::test::wait_until([&] { return release.load(); }, 10s);
    first_done = true;
  });
  worker.post([&] { second_ran = true; });
  ASSERT_TRUE(duo::test::wait_until([&] { return started.load(); }, 10s));
  // Lets the first task end once stop() has begun (post() refuses from then on).
  std::thread releaser([&] {
    duo::test::wait_until([&] { return !worker.post([] {}); }, 10s);
    release = true;
  });
  worker.stop();
  releaser.join();
  EXPECT_TRUE(first_done.load()) << "stop() returned before the running task ended";
  EXPECT_FALSE(second_ran.load()) << "a queued task ran after stop()";
  EXPECT_FALSE(worker.post([&] { second_ran = true; }));
}

TEST(ServiceWorker, ATaskThatThrowsDoesNotStopTheWorker) {
  std::atomic<bool> ran{false};
  RequestWorker worker("/test");
  worker.post([] { throw std::runtime_error("bad request"); });
  worker.post([&] { ran = true; });
  EXPECT_TRUE(duo::test::wait_until([&] { return ran.load(); }, 10s));
}

// A handler that drops the last reference to its server destroys the server's worker from the
// worker's own thread: it must not wait for itself.
TEST(ServiceWorker, ATaskMayDestroyItsOwnWorker) {
  auto worker = std::make_shared<RequestWorker>("/test");
  std::atomic<bool> ours_dropped{false}, destroyed{false};
  worker->post([&, last = worker]() mutable {
    duo::test::wait_until([&] { return ours_dropped.load(); }, 10s);
    last.reset();  // the last reference: ~RequestWorker on its own thread
    destroyed = true;
  });
  worker.reset();
  ours_dropped = true;
  EXPECT_TRUE(duo::test::wait_until([&] { return destroyed.load(); }, 10s));
}

}  // namespace
