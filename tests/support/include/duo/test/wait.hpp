#pragma once
// Waiting on a condition with a deadline: the tests' only way to wait (no bare sleeps).

#include <chrono>
#include <thread>

namespace duo::test {

//! Polls `condition` until it holds or `timeout` passes; returns whether it held.
template <typename Predicate>
bool wait_until(Predicate&& condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll = std::chrono::milliseconds(2)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return condition();
    std::this_thread::sleep_for(poll);
  }
  return true;
}

}  // namespace duo::test
