#pragma once
// The planning service's workers: a fixed pool planning requests from a bounded queue, each
// cancellable, with progress reported per request. No DDS here: the program wires it to topics.

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "duo/common/config/fields.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"
#include "duo/planner/request.hpp"
#include "duo/planner_service/error_code.hpp"

namespace duo::planner_service {

//! A thread and a scenario each: more than these is a typo, not a machine
//! (docs/planning_service.md).
inline constexpr int kMaxWorkers = 64;
inline constexpr int kMaxQueue = 1000;

struct PoolConfig {
  int workers{0};      // 0: cores - 1, at least 1
  int queue_limit{8};  // requests waiting beyond the running ones; more are refused (busy)
  int effective_workers() const;

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("workers", workers, "", Rule::in(0, kMaxWorkers),
            "planning workers; 0 = cores - 1, at least 1");
    a.field("queue_limit", queue_limit, "", Rule::in(0, kMaxQueue),
            "requests that may wait beyond the running ones; more get busy");
  }
};

//! Why a finished job has no plan of its own (for error replies). kFailed: the planner threw
//! (it promises not to), as opposed to an error plan it returned, which is kPlanned.
enum class JobEnd { kPlanned, kCancelled, kShuttingDown, kFailed };

//! The error_code of a finished job's reply, decided here alone: none for a plan (ok or
//! infeasible); for an error plan the planner returned, bad_request when its limits were the
//! request's fault, internal when a stage failed unexpectedly, planning_failed otherwise (no
//! path, too many points, its time limit: retrying it as is will not help).
std::optional<ErrorCode> error_code_of(const core::Plan& plan, JobEnd end,
                                       planner::PlanFailure failure);

struct JobCallbacks {
  //! From a worker thread, never two at once for one job.
  std::function<void(const planner::Progress&)> on_progress;
  //! Exactly once per accepted job, from a worker thread (or from cancel()/shutdown() for a
  //! job still queued). The plan is an error plan when the job did not plan; `failure` is
  //! the planner's own reason for an error plan it returned (kNone otherwise).
  std::function<void(const core::Plan&, JobEnd, planner::PlanFailure failure)> on_done;
};

class PlanningPool {
 public:
  enum class Submit { kAccepted, kBusy, kShuttingDown, kDuplicateId };

  PlanningPool(PoolConfig config, planner::PlanLimits limits);
  ~PlanningPool();  // shutdown()
  PlanningPool(const PlanningPool&) = delete;
  PlanningPool& operator=(const PlanningPool&) = delete;

  //! Queues a job; never blocks. max_time_s > 0 lowers the pool's time limit for this job.
  Submit submit(const std::string& id, core::Scenario scenario, double max_time_s,
                JobCallbacks callbacks);
  //! Cancels a queued or running job; a running one stops at its next iteration (well within
  //! a second) and frees its worker. False when no such job.
  bool cancel(const std::string& id);
  //! Refuses new jobs, ends every job (on_done with kShuttingDown) and joins the workers.
  void shutdown();

  std::size_t queued() const;
  std::size_t running() const;
  int workers() const { return static_cast<int>(threads_.size()); }

 private:
  struct Job {
    std::string id;
    core::Scenario scenario;
    double max_time_s{0};
    JobCallbacks callbacks;
    std::atomic<bool> cancelled{false};
  };
  void work();

  PoolConfig config_;
  planner::PlanLimits limits_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::map<std::string, std::shared_ptr<Job>> running_;
  bool stopping_{false};
  std::vector<std::thread> threads_;
};

}  // namespace duo::planner_service
