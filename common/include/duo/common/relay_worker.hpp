#pragma once
// Runs `publish` on a thread of its own after each changed() (several changes before it runs
// coalesce into one call). The stop's relays go out through it: a DDS callback must not
// publish on a topic its own reader hears, since the intra-process delivery would re-enter
// that reader's callback while it holds the reader's lock (a deadlock).

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace duo::common {

class RelayWorker {
 public:
  explicit RelayWorker(std::function<void()> publish) : publish_(std::move(publish)) {
    thread_ = std::thread([this] { run(); });
  }
  ~RelayWorker() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  RelayWorker(const RelayWorker&) = delete;
  RelayWorker& operator=(const RelayWorker&) = delete;

  //! Asks for a call of `publish` (from any thread, at once).
  void changed() {
    {
      std::lock_guard lock(mutex_);
      pending_ = true;
    }
    wake_.notify_all();
  }

 private:
  void run() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return pending_ || stopping_; });
      if (!pending_) return;  // stopping, nothing left to publish
      pending_ = false;
      lock.unlock();
      publish_();
      lock.lock();
    }
  }

  std::function<void()> publish_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_{false};
  bool stopping_{false};
  std::thread thread_;
};

}  // namespace duo::common
