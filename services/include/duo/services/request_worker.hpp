#pragma once
// The thread a ServiceServer runs its handler on. Fast DDS calls a reader's listener with that
// reader's lock held and, when the client is in the same process, from inside the client's
// write with its writer's lock held too. A handler that waits there (reply() waits for the
// client's reply reader; a handler may wait for its own work) stalls the discovery that needs
// those locks: the very match reply() waits for could not come until the wait gave up. So the
// listener only queues the request, and the handler runs here, holding no DDS lock.

#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace duo::services::detail {

//! Runs the tasks posted to it one at a time, in the order posted, on a thread of its own.
class RequestWorker {
 public:
  //! `name` (the service) names the worker in the log when a task throws.
  explicit RequestWorker(std::string name);
  ~RequestWorker();  // stop()
  RequestWorker(const RequestWorker&) = delete;
  RequestWorker& operator=(const RequestWorker&) = delete;

  //! Queues a task (from any thread, at once). False once stop() has begun: the task is
  //! dropped.
  bool post(std::function<void()> task);
  //! Drops the queued tasks, waits for the running one and ends the thread. Called from a task
  //! (a handler that drops the last reference to its server), it does not wait for itself: the
  //! thread ends once that task returns, touching nothing of ours.
  void stop();

 private:
  struct State;  // shared with the thread, so that it may outlive us (see stop())
  static void run(const std::shared_ptr<State>& state);
  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace duo::services::detail
