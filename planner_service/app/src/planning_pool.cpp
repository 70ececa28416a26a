#include "duo/planner_service/planning_pool.hpp"

#include <algorithm>
#include <stdexcept>

#include "duo/common/log.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner_service/error_plan.hpp"

namespace duo::planner_service {

int PoolConfig::effective_workers() const {
  if (workers > 0) return workers;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, cores - 1);
}

PlanningPool::PlanningPool(PoolConfig config, planner::PlanLimits limits)
    : config_(config), limits_(limits) {
  config::validate(config_, "planning pool");
  limits_.validate();
  const int n = config_.effective_workers();
  for (int i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
}

PlanningPool::~PlanningPool() { shutdown(); }

PlanningPool::Submit PlanningPool::submit(const std::string& id, core::Scenario scenario,
                                          double max_time_s, JobCallbacks callbacks) {
  std::lock_guard lock(mutex_);
  if (stopping_) return Submit::kShuttingDown;
  if (running_.count(id)) return Submit::kDuplicateId;
  for (const auto& j : queue_) {
    if (j->id == id) return Submit::kDuplicateId;
  }
  // The queue bound counts requests beyond the ones a free worker would take at once.
  const std::size_t idle = threads_.size() - std::min(threads_.size(), running_.size());
  if (queue_.size() >= idle + static_cast<std::size_t>(config_.queue_limit)) return Submit::kBusy;
  auto job = std::make_shared<Job>();
  job->id = id;
  job->scenario = std::move(scenario);
  job->max_time_s = max_time_s;
  job->callbacks = std::move(callbacks);
  queue_.push_back(std::move(job));
  cv_.notify_one();
  return Submit::kAccepted;
}

bool PlanningPool::cancel(const std::string& id) {
  std::shared_ptr<Job> queued;
  {
    std::lock_guard lock(mutex_);
    if (auto it = running_.find(id); it != running_.end()) {
      it->second->cancelled = true;
      return true;
    }
    auto it = std::find_if(queue_.begin(), queue_.end(), [&](auto& j) { return j->id == id; });
    if (it == queue_.end()) return false;
    queued = *it;
    queue_.erase(it);
  }
  if (queued->callbacks.on_done) {
    queued->callbacks.on_done(error_plan(queued->scenario, "cancelled"), JobEnd::kCancelled,
                              planner::PlanFailure::kCancelled);
  }
  return true;
}

void PlanningPool::shutdown() {
  std::deque<std::shared_ptr<Job>> dropped;
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    dropped.swap(queue_);
    for (auto& [id, job] : running_) job->cancelled = true;
  }
  cv_.notify_all();
  for (auto& j : dropped) {
    if (j->callbacks.on_done) {
      j->callbacks.on_done(error_plan(j->scenario, "shutting down"), JobEnd::kShuttingDown,
                           planner::PlanFailure::kCancelled);
    }
  }
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

std::size_t PlanningPool::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t PlanningPool::running() const {
  std::lock_guard lock(mutex_);
  return running_.size();
}

void PlanningPool::work() {
  auto log = log::get("planner_service");
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = queue_.front();
      queue_.pop_front();
      running_[job->id] = job;
    }
    planner::PlanRequestOptions options;
    options.limits = limits_;
    if (job->max_time_s > 0) {
      options.limits.max_planning_time_s =
          std::min(options.limits.max_planning_time_s, job->max_time_s);
    }
    // Each job already runs on its own worker: its net-length search shares the cores with
    // the other workers instead of taking them all.
    options.limits.max_threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                                 std::max(1, static_cast<int>(threads_.size())));
    options.on_progress = job->callbacks.on_progress;
    options.is_cancelled = [job] { return job->cancelled.load(); };

    core::Plan plan;
    planner::PlanFailure failure = planner::PlanFailure::kNone;
    bool threw = false;
    try {
      planner::PlanOutcome outcome = planner::Planner(options).run(job->scenario);
      plan = std::move(outcome.plan);
      failure = outcome.failure;
    } catch (const std::exception& e) {  // run() promises not to throw; be safe regardless
      log->error("request {}: the planner threw: {}", job->id, e.what());
      plan = error_plan(job->scenario, std::string("planner failed: ") + e.what());
      failure = planner::PlanFailure::kInternal;
      threw = true;
    }
    bool stopping = false;
    {
      std::lock_guard lock(mutex_);
      running_.erase(job->id);
      stopping = stopping_;
    }
    JobEnd end = threw ? JobEnd::kFailed : JobEnd::kPlanned;
    if (job->cancelled.load() && plan.status == core::PlanStatus::kError) {
      end = stopping ? JobEnd::kShuttingDown : JobEnd::kCancelled;
      plan = error_plan(job->scenario, stopping ? "shutting down" : "cancelled");
    }
    log->info("request {}: {}{}", job->id, core::to_string(plan.status),
              plan.message.empty() ? "" : " (" + plan.message + ")");
    if (job->callbacks.on_done) job->callbacks.on_done(plan, end, failure);
  }
}

std::optional<ErrorCode> error_code_of(const core::Plan& plan, JobEnd end,
                                       planner::PlanFailure failure) {
  switch (end) {
    case JobEnd::kCancelled:
      return ErrorCode::kCancelled;
    case JobEnd::kShuttingDown:
      return ErrorCode::kShuttingDown;
    case JobEnd::kFailed:
      return ErrorCode::kInternal;
    case JobEnd::kPlanned:
      break;
  }
  if (plan.status != core::PlanStatus::kError) return std::nullopt;
  switch (failure) {
    case planner::PlanFailure::kBadLimits:
      return ErrorCode::kBadRequest;
    case planner::PlanFailure::kCancelled:
      return ErrorCode::kCancelled;
    case planner::PlanFailure::kInternal:
      return ErrorCode::kInternal;
    case planner::PlanFailure::kNone:  // an error plan without a reason: the planner's fault
      return ErrorCode::kInternal;
    case planner::PlanFailure::kNoPath:
    case planner::PlanFailure::kTooManyPoints:
    case planner::PlanFailure::kTimeLimit:
      return ErrorCode::kPlanningFailed;
  }
  return ErrorCode::kInternal;
}

}  // namespace duo::planner_service
