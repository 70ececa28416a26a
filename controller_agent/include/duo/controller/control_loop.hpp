#pragma once
// The agent's control loop without DDS: the inputs from any thread, and the timing of the
// cycles. A cycle runs the moment a fresh pose arrives (so the torque follows the pose by the
// computation, not by up to a period); when no pose has come for a period it runs on the last
// pose extrapolated by the wheel odometry, 1.25 periods right after a pose so that a pose
// stream at the loop's own rate, with jitter, drives the loop by itself instead of racing the
// fallback. A fixed-phase RateLoop would add up to a period of latency whenever the pose's
// phase drifts across its slot boundary (docs/performance.md). The loop records the intervals
// between cycles (controller_status.loop) and counts an interval over two periods as an
// overrun; controller_status is due every 1/status_rate_hz, and at once with the cycle after a
// change of state or plan, so that the partner's start handshake hears of it within a cycle.
//
// step() takes the time, so tests drive the timing on a simulated clock; wait_and_step() is
// the blocking form the program's loop thread calls.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "duo/common/rate_loop.hpp"
#include "duo/controller/agent.hpp"

namespace duo::controller {

//! What one cycle gives the program to publish.
struct LoopCycle {
  AgentOutput output;
  std::uint32_t seq{0};               // wheel_torque.seq
  std::optional<AgentStatus> status;  // controller_status, when due with this cycle
  bool fresh_pose{false};             // the cycle was triggered by a new pose
};

//! A plan offered to the agent, and the status to publish at once when it was refused.
struct PlanOffer {
  PlanDecision decision;
  std::optional<AgentStatus> refusal_status;
};

class ControlLoop {
 public:
  using Clock = Agent::Clock;

  //! Builds the agent (validating `config`); the first fallback cycle is a period after
  //! `start`, the first status is due with the first cycle.
  ControlLoop(AgentConfig config, const duo::RobotDescription& robot, Clock::time_point start);

  // Inputs, from any thread (each takes the loop's lock).
  PlanOffer offer_plan(const AgentPlan& plan, double wall_now, Clock::time_point now);
  //! Also wakes wait_and_step(): a fresh pose runs a cycle at once.
  void on_pose(const Vec3& q, double stamp, Clock::time_point received);
  void on_velocity(const Vec2& v, Clock::time_point received);
  void on_stop(bool engage, const std::string& who, const std::string& why, Clock::time_point now);
  void on_partner_status(const PartnerReport& report, Clock::time_point received);

  //! One cycle at `now`: steps the agent, records the interval since the previous cycle and
  //! sets the next deadline.
  LoopCycle step(Clock::time_point now, double wall_now);
  //! Blocks until a fresh pose or the deadline, then runs step() at the steady clock's now
  //! and `wall_now()`; nullopt once stop() was called.
  std::optional<LoopCycle> wait_and_step(const std::function<double()>& wall_now);
  //! Ends wait_and_step() (now and for every later call).
  void stop();

  //! When the loop runs a cycle without a fresh pose.
  Clock::time_point deadline() const;
  duo::common::LoopStats stats() const { return recorder_.snapshot(); }
  AgentStatus status() const;
  //! The seq the next wheel_torque carries (the program's final zero command uses it).
  std::uint32_t next_seq() const;
  const AgentConfig& config() const { return agent_.config(); }

 private:
  LoopCycle step_locked(Clock::time_point now, double wall_now);
  void record_interval(Clock::time_point now);

  mutable std::mutex mutex_;
  std::condition_variable pose_arrived_;
  Agent agent_;
  const Clock::duration period_;
  const Clock::duration status_period_;
  std::uint64_t pose_seq_{0};
  std::uint64_t used_pose_{0};
  std::uint32_t seq_{0};
  bool stopping_{false};
  Clock::time_point deadline_;
  Clock::time_point next_status_;
  std::optional<std::pair<AgentState, std::uint32_t>> published_;  // state, plan of the last status
  std::optional<Clock::time_point> last_cycle_;
  duo::common::PeriodRecorder recorder_;
};

}  // namespace duo::controller
