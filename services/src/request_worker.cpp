#include "duo/services/request_worker.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>

#include "duo/common/log.hpp"

namespace duo::services::detail {

struct RequestWorker::State {
  std::string name;
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::function<void()>> tasks;
  bool stopping{false};
};

void RequestWorker::run(const std::shared_ptr<State>& state) {
  std::unique_lock lock(state->mutex);
  while (true) {
    state->wake.wait(lock, [&] { return state->stopping || !state->tasks.empty(); });
    if (state->stopping) return;
    std::function<void()> task = std::move(state->tasks.front());
    state->tasks.pop_front();
    lock.unlock();
    try {
      task();
    } catch (const std::exception& e) {
      log::get("services")->error("handler of {} threw: {}", state->name, e.what());
    } catch (...) {
      log::get("services")->error("handler of {} threw a non-standard exception", state->name);
    }
    task = nullptr;  // its captures go before we look at the queue again
    lock.lock();
  }
}

RequestWorker::RequestWorker(std::string name) : state_(std::make_shared<State>()) {
  state_->name = std::move(name);
  thread_ = std::thread([state = state_] { run(state); });
}

RequestWorker::~RequestWorker() { stop(); }

bool RequestWorker::post(std::function<void()> task) {
  {
    std::lock_guard lock(state_->mutex);
    if (state_->stopping) return false;
    state_->tasks.push_back(std::move(task));
  }
  state_->wake.notify_one();
  return true;
}

void RequestWorker::stop() {
  std::deque<std::function<void()>> dropped;
  {
    std::lock_guard lock(state_->mutex);
    state_->stopping = true;
    dropped.swap(state_->tasks);
  }
  state_->wake.notify_all();
  if (!thread_.joinable()) return;
  if (thread_.get_id() == std::this_thread::get_id()) {
    thread_.detach();
  } else {
    thread_.join();
  }
}

}  // namespace duo::services::detail
