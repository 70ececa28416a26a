#include "duo/controller/agent.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "duo/common/log.hpp"
#include "duo/controller/model_based_controller.hpp"
#include "duo/controller/mrac_controller.hpp"

namespace duo::controller {

namespace {
// A number for a message: fixed, to `digits` decimals (not std::to_string's six).
std::string fixed(double value, int digits) {
  std::ostringstream os;
  os.precision(digits);
  os << std::fixed << value;
  return os.str();
}
std::string ms(double seconds) { return fixed(seconds * 1e3, 0) + " ms"; }
std::string secs(double seconds) { return fixed(seconds, 3) + " s"; }

// The start of an idle reason after a clear that did not resume plan `id`: written by rearm
// and read in the partner's reports, so one spelling serves both.
std::string not_resumed(std::uint32_t id) {
  return "stop cleared; plan " + std::to_string(id) + " not resumed";
}
bool active(AgentState s) {
  return s == AgentState::kWaiting || s == AgentState::kTracking || s == AgentState::kHolding;
}
}  // namespace

Agent::Agent(AgentConfig config, const duo::RobotDescription& robot)
    : config_(std::move(config)), model_(config_.model_of(robot)) {
  duo::config::validate(config_, "controller config");
  config_.check_names();
  if (config_.controller.kind == ControllerKind::kMrac) {
    controller_ = std::make_unique<MracController>(config_.mrac_config(robot));
  } else {
    controller_ = std::make_unique<ModelBasedController>(config_.model_based_config(robot));
  }
  status_.controller = controller_->name();
  status_.net_length = config_.controller.net_length;
  status_.reason = "no plan yet";
}

Agent::~Agent() = default;

double Agent::age(std::optional<Clock::time_point> t, Clock::time_point now) const {
  if (!t) return INFINITY;
  return std::chrono::duration<double>(now - *t).count();
}

void Agent::enter(AgentState s, std::string reason) {
  if (s != status_.state || reason != status_.reason) {
    auto log = duo::log::get("controller");
    if (s == AgentState::kStopped) {
      log->warn("{}: {} -> stopped: {}", config_.robot, to_string(status_.state), reason);
    } else {
      log->info("{}: {} -> {}{}{}", config_.robot, to_string(status_.state), to_string(s),
                reason.empty() ? "" : ": ", reason);
    }
  }
  status_.state = s;
  status_.reason = std::move(reason);
}

void Agent::stop(std::string reason) { enter(AgentState::kStopped, std::move(reason)); }

PlanDecision Agent::offer_plan(const AgentPlan& plan, double wall_now, Clock::time_point now) {
  auto log = duo::log::get("controller");
  const auto refuse = [&](std::string why) {
    why = "plan " + std::to_string(plan.plan_id) + " refused: " + why;
    log->warn("{}: {}", config_.robot, why);
    // A refusal is reported but does not disturb a plan being executed.
    if (status_.state == AgentState::kIdle || status_.state == AgentState::kDone) {
      enter(status_.state, why);
    }
    return PlanDecision{false, why};
  };
  if (plan_ && plan.plan_id == plan_->plan_id && plan.start_time == plan_->start_time) {
    return {true, "plan " + std::to_string(plan.plan_id) + " already accepted"};
  }
  const std::string partner = config_.partner_name();
  const std::vector<PlanPoint>* mine = nullptr;
  if (plan.left_robot == config_.robot && plan.right_robot == partner) mine = &plan.left;
  if (plan.right_robot == config_.robot && plan.left_robot == partner) mine = &plan.right;
  if (mine == nullptr) {
    return refuse("it is for robots '" + plan.left_robot + "' and '" + plan.right_robot +
                  "', not '" + config_.robot + "' with '" + partner + "'");
  }
  if (!std::isfinite(plan.start_time) || plan.start_time < wall_now) {
    return refuse("its start is " + secs(wall_now - plan.start_time) + " in the past");
  }
  if (plan.start_time - wall_now > config_.safety.max_start_delay) {
    return refuse("its start is " + secs(plan.start_time - wall_now) +
                  " ahead, more than safety.max_start_delay");
  }
  const auto max_points = static_cast<std::size_t>(config_.safety.max_plan_points);
  if (plan.left.size() > max_points || plan.right.size() > max_points) {
    return refuse("it has " + std::to_string(std::max(plan.left.size(), plan.right.size())) +
                  " points in a trajectory, more than safety.max_plan_points (" +
                  std::to_string(max_points) + ")");
  }
  if (plan.left.size() != plan.right.size()) {
    return refuse("left has " + std::to_string(plan.left.size()) + " points, right " +
                  std::to_string(plan.right.size()));
  }
  try {
    reference_.emplace(*mine);
  } catch (const std::invalid_argument& e) {
    return refuse(e.what());
  }
  plan_ = plan;
  status_.plan_id = plan.plan_id;
  status_.tracking_error_rms = status_.tracking_error_max = 0;
  error_sq_sum_ = 0;
  error_samples_ = 0;
  hold_started_.reset();
  last_step_.reset();
  // A new plan clears a stop of our own making, not an operator's /duo/stop.
  if (stop_engaged_) {
    enter(AgentState::kStopped, stop_reason_);
  } else {
    enter(AgentState::kWaiting, "plan " + std::to_string(plan.plan_id) + " starts in " +
                                    secs(plan.start_time - wall_now));
  }
  (void)now;
  return {true, "plan " + std::to_string(plan.plan_id) + " accepted"};
}

void Agent::on_pose(const Vec3& q, double stamp, Clock::time_point received) {
  pose_ = q;
  pose_stamp_ = stamp;
  pose_time_ = received;
}

void Agent::on_velocity(const Vec2& v, Clock::time_point received) {
  velocity_ = v;
  velocity_time_ = received;
}

void Agent::on_stop(bool engage, const std::string& who, const std::string& why,
                    Clock::time_point) {
  if (engage) {
    stop_engaged_ = true;
    stop_reason_ = "stop from " + who + (why.empty() ? "" : ": " + why);
    stop(stop_reason_);
  } else if (stop_engaged_ || status_.state == AgentState::kStopped) {
    stop_engaged_ = false;
    rearm_pending_ = true;  // resolved in the next step, where the clocks are known
  }
}

void Agent::on_partner_status(const PartnerReport& report, Clock::time_point received) {
  partner_ = report;
  partner_time_ = received;
}

std::optional<std::string> Agent::safety_fault(Clock::time_point now, double plan_time) const {
  const SafetyConfig& s = config_.safety;
  if (stop_engaged_) return stop_reason_;
  const double pose_age = age(pose_time_, now);
  if (pose_age > s.pose_timeout) {
    return pose_ ? "stale pose: none for " + ms(pose_age) : std::string("stale pose: none yet");
  }
  const double velocity_age = age(velocity_time_, now);
  if (velocity_age > s.velocity_timeout) {
    return velocity_time_ ? "stale velocity: no wheel odometry for " + ms(velocity_age)
                          : std::string("stale velocity: no wheel odometry yet");
  }
  if (config_.controller.require_partner) {
    if (auto fault = partner_fault(now, plan_time)) return fault;
  }
  if (last_step_) {
    const double steady_dt = std::chrono::duration<double>(now - *last_step_).count();
    const double jump = (plan_time - last_plan_time_) - steady_dt;
    if (std::abs(jump) > s.clock_jump) {
      return "stale plan: the wall clock jumped by " + secs(jump);
    }
  }
  return std::nullopt;
}

std::optional<std::string> Agent::partner_silence(Clock::time_point now) const {
  const std::string partner = config_.partner_name();
  if (!partner_) return "partner " + partner + " not heard yet";
  const double partner_age = age(partner_time_, now);
  if (partner_age > config_.safety.partner_timeout) {
    return "partner " + partner + " silent for " + ms(partner_age);
  }
  return std::nullopt;
}

std::optional<std::string> Agent::partner_not_ready(Clock::time_point now) const {
  if (auto silent = partner_silence(now)) return silent;
  const PartnerReport& p = *partner_;
  const bool ready = p.plan_id == plan_->plan_id &&
                     (p.state == AgentState::kWaiting || p.state == AgentState::kTracking);
  if (ready) return std::nullopt;
  return "partner " + config_.partner_name() + " has not accepted it (it is " + to_string(p.state) +
         " on plan " + std::to_string(p.plan_id) + (p.reason.empty() ? "" : ": " + p.reason) + ")";
}

bool Agent::partner_declined_resume(Clock::time_point now) const {
  if (!partner_ || !plan_ || age(armed_at_, now) > config_.safety.partner_timeout) return false;
  const PartnerReport& p = *partner_;
  return p.state == AgentState::kIdle && p.plan_id == plan_->plan_id &&
         p.reason.rfind(not_resumed(plan_->plan_id), 0) == 0;
}

std::optional<std::string> Agent::partner_fault(Clock::time_point now, double plan_time) const {
  if (auto silent = partner_silence(now)) return silent;
  const PartnerReport& p = *partner_;
  const std::string partner = "partner " + config_.partner_name();
  if (p.plan_id != plan_->plan_id) {
    return partner + " is " + to_string(p.state) + " on plan " + std::to_string(p.plan_id) +
           ", not on plan " + std::to_string(plan_->plan_id);
  }
  switch (p.state) {
    case AgentState::kStopped: {
      // A partner that stopped on its own account (its pose, its error) stops us too: the net
      // joins the robots. Right after we (re)armed, a partner stopped by /duo/stop (we got the
      // same stop and clear) or by its partner check (of us, while we were stopped) is an echo
      // of the state we just left: it re-arms within a status period. A partner still stopped
      // after that is not driving beside us, whatever its reason.
      const bool echo = p.reason.rfind("stop from ", 0) == 0 || p.reason.rfind("partner ", 0) == 0;
      if (echo && age(armed_at_, now) <= config_.safety.partner_timeout) return std::nullopt;
      return partner + " stopped: " + p.reason;
    }
    case AgentState::kWaiting:
      // Its clock or its status may trail ours by a status period at the start, not longer.
      if (plan_time <= config_.safety.partner_timeout) return std::nullopt;
      return partner + " has not started plan " + std::to_string(plan_->plan_id);
    case AgentState::kTracking:
    case AgentState::kHolding:
      return std::nullopt;
    case AgentState::kDone:
      // Done holds zero torque: beside us only once we hold the final pose as well.
      if (status_.state == AgentState::kHolding) return std::nullopt;
      return partner + " is done while we track plan " + std::to_string(plan_->plan_id);
    case AgentState::kIdle:
      break;
  }
  return partner + " is " + to_string(p.state) + (p.reason.empty() ? "" : ": " + p.reason);
}

void Agent::rearm(Clock::time_point now, double wall_now) {
  rearm_pending_ = false;
  armed_at_ = now;
  last_step_.reset();
  if (!plan_) {
    enter(AgentState::kIdle, "stop cleared; no plan");
    return;
  }
  const double t = wall_now - plan_->start_time;
  if (t < 0) {
    enter(AgentState::kWaiting, "stop cleared");
    return;
  }
  // A plan under way is resumed only where the robot still is on it: after a long stop the
  // reference has moved on (or the robot was carried back), and resuming would only end in a
  // tracking-error stop that leaves the agent `stopped` for the next mission's preflight.
  const Vec3 ref = reference_->at(std::min(t, reference_->end_time())).q;
  const double off = pose_ ? std::hypot(ref.x() - pose_->x(), ref.y() - pose_->y()) : INFINITY;
  if (off > config_.safety.tracking_error_max) {
    enter(AgentState::kIdle, not_resumed(plan_->plan_id) + ": " +
                                 (pose_ ? "its reference is " + fixed(off, 3) + " m away"
                                        : std::string("no pose yet")));
    return;
  }
  if (t <= reference_->end_time()) {
    enter(AgentState::kTracking, "stop cleared");
  } else {
    enter(AgentState::kHolding, "stop cleared");
  }
}

AgentOutput Agent::step(Clock::time_point now, double wall_now) {
  AgentOutput out;
  if (rearm_pending_ && !stop_engaged_) rearm(now, wall_now);
  const double plan_time = plan_ ? wall_now - plan_->start_time : 0.0;
  status_.plan_time = plan_time;

  if (active(status_.state)) {
    // Waiting is allowed to lack inputs; they are checked once the plan starts.
    if (status_.state == AgentState::kWaiting && plan_time >= 0) {
      // The start handshake: never drive unless the partner has taken the same plan.
      const auto not_ready =
          config_.controller.require_partner ? partner_not_ready(now) : std::nullopt;
      if (not_ready) {
        stop("plan " + std::to_string(plan_->plan_id) + " not started: " + *not_ready);
      } else {
        armed_at_ = now;
        enter(AgentState::kTracking, "");
      }
    }
    if (status_.state == AgentState::kTracking || status_.state == AgentState::kHolding) {
      if (partner_declined_resume(now)) {
        // Idle, not stopped: stopped would refuse the next mission's preflight until another
        // release, for a plan neither robot drives any more.
        enter(AgentState::kIdle, not_resumed(plan_->plan_id) + ": partner " +
                                     config_.partner_name() + " did not resume it");
      } else if (const auto fault = safety_fault(now, plan_time)) {
        stop(*fault);
      }
    } else if (status_.state == AgentState::kWaiting && stop_engaged_) {
      stop(stop_reason_);
    }
  }
  const auto previous_step = last_step_;
  last_step_ = now;
  last_plan_time_ = plan_time;

  if (status_.state == AgentState::kTracking && plan_time > reference_->end_time()) {
    hold_started_ = now;
    enter(AgentState::kHolding, "plan ended; holding the final pose");
  }
  if (status_.state == AgentState::kHolding && hold_started_ &&
      age(hold_started_, now) > config_.safety.hold_time) {
    enter(AgentState::kDone, "plan " + std::to_string(plan_->plan_id) + " complete");
  }
  if (status_.state == AgentState::kHolding && !hold_started_) hold_started_ = now;

  if (status_.state != AgentState::kTracking && status_.state != AgentState::kHolding) {
    status_.torque = {};
    status_.saturated = false;
    status_.adaptive = controller_->adaptive_state();
    return out;
  }

  // Pose extrapolated to now with the wheel velocity: the pose may be up to one pose
  // period old (>= 30 Hz), the velocity is fresher (100-500 Hz).
  const double dt_pose = std::min(age(pose_time_, now), config_.safety.pose_timeout);
  const Vec3 q = *pose_ + pose_rate(model_, *pose_, velocity_) * dt_pose;

  ControlInput in;
  in.q = q;
  in.v = velocity_;
  in.ref = reference_->at(status_.state == AgentState::kHolding ? reference_->end_time() + 1.0
                                                                : plan_time);
  // The adaptive laws integrate over the real interval (cycles follow the pose's arrivals).
  in.dt = previous_step ? std::clamp(std::chrono::duration<double>(now - *previous_step).count(),
                                     0.0, 2.0 / config_.controller.rate_hz)
                        : 1.0 / config_.controller.rate_hz;
  in.adapt = status_.state == AgentState::kTracking;
  const ControlOutput c = controller_->compute(in);

  const TrackingErrors& e = c.desired.errors;
  status_.tracking_error = e.position();
  status_.heading_error = e.ephi;
  error_sq_sum_ += e.position() * e.position();
  ++error_samples_;
  status_.tracking_error_rms = std::sqrt(error_sq_sum_ / static_cast<double>(error_samples_));
  status_.tracking_error_max = std::max(status_.tracking_error_max, e.position());
  status_.adaptive = controller_->adaptive_state();
  if (e.position() > config_.safety.tracking_error_max) {
    stop("tracking error " + fixed(e.position(), 3) + " m exceeds " +
         fixed(config_.safety.tracking_error_max, 3) + " m");
    status_.torque = {};
    status_.saturated = false;
    return out;
  }
  status_.torque = c.torque;
  status_.saturated = c.saturated;
  out.torque = c.torque;
  out.from_pose = true;
  out.pose_stamp = pose_stamp_;
  return out;
}

}  // namespace duo::controller
