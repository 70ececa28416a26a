#include "duo/controller/control_loop.hpp"

namespace duo::controller {

namespace {
ControlLoop::Clock::duration seconds(double s) {
  return std::chrono::duration_cast<ControlLoop::Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

ControlLoop::ControlLoop(AgentConfig config, const duo::RobotDescription& robot,
                         Clock::time_point start)
    : agent_(std::move(config), robot),
      period_(seconds(1.0 / agent_.config().controller.rate_hz)),
      status_period_(seconds(1.0 / agent_.config().controller.status_rate_hz)),
      deadline_(start + period_),
      next_status_(start) {}

PlanOffer ControlLoop::offer_plan(const AgentPlan& plan, double wall_now, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  PlanOffer offer{agent_.offer_plan(plan, wall_now, now), std::nullopt};
  if (!offer.decision.accepted) {
    // A refusal is reported at once, whatever the agent is doing.
    offer.refusal_status = agent_.status();
    offer.refusal_status->reason = offer.decision.reason;
  }
  return offer;
}

void ControlLoop::on_pose(const Vec3& q, double stamp, Clock::time_point received) {
  {
    std::lock_guard lock(mutex_);
    agent_.on_pose(q, stamp, received);
    ++pose_seq_;
  }
  pose_arrived_.notify_one();
}

void ControlLoop::on_velocity(const Vec2& v, Clock::time_point received) {
  std::lock_guard lock(mutex_);
  agent_.on_velocity(v, received);
}

void ControlLoop::on_stop(bool engage, const std::string& who, const std::string& why,
                          Clock::time_point now) {
  std::lock_guard lock(mutex_);
  agent_.on_stop(engage, who, why, now);
}

void ControlLoop::on_partner_status(const PartnerReport& report, Clock::time_point received) {
  std::lock_guard lock(mutex_);
  agent_.on_partner_status(report, received);
}

LoopCycle ControlLoop::step(Clock::time_point now, double wall_now) {
  std::lock_guard lock(mutex_);
  return step_locked(now, wall_now);
}

std::optional<LoopCycle> ControlLoop::wait_and_step(const std::function<double()>& wall_now) {
  std::unique_lock lock(mutex_);
  pose_arrived_.wait_until(lock, deadline_, [&] { return pose_seq_ != used_pose_ || stopping_; });
  if (stopping_) return std::nullopt;
  return step_locked(Clock::now(), wall_now());
}

void ControlLoop::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  pose_arrived_.notify_all();
}

ControlLoop::Clock::time_point ControlLoop::deadline() const {
  std::lock_guard lock(mutex_);
  return deadline_;
}

AgentStatus ControlLoop::status() const {
  std::lock_guard lock(mutex_);
  return agent_.status();
}

std::uint32_t ControlLoop::next_seq() const {
  std::lock_guard lock(mutex_);
  return seq_;
}

LoopCycle ControlLoop::step_locked(Clock::time_point now, double wall_now) {
  LoopCycle c;
  c.fresh_pose = pose_seq_ != used_pose_;
  used_pose_ = pose_seq_;
  c.output = agent_.step(now, wall_now);
  c.seq = seq_++;
  const AgentStatus& status = agent_.status();
  const std::pair<AgentState, std::uint32_t> shown{status.state, status.plan_id};
  if (now >= next_status_ || published_ != shown) {
    c.status = status;
    published_ = shown;
    next_status_ = now + status_period_;
  }
  record_interval(now);
  // After a pose, wait a little longer than a period for the next one before falling back.
  deadline_ = now + (c.fresh_pose ? period_ * 5 / 4 : period_);
  return c;
}

void ControlLoop::record_interval(Clock::time_point now) {
  if (last_cycle_) {
    const auto interval = now - *last_cycle_;
    recorder_.record(std::chrono::duration<double>(interval).count());
    if (interval > 2 * period_) recorder_.count_overrun();
  }
  last_cycle_ = now;
}

}  // namespace duo::controller
