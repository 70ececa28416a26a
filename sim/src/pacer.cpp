#include "duo/sim/pacer.hpp"

#include <cmath>
#include <stdexcept>
#include <thread>

#include "duo/common/input.hpp"

namespace duo::sim {

std::optional<double> parse_speed(const std::string& text) {
  if (text == "max") return std::nullopt;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw std::invalid_argument("--speed: expected a number or \"max\", got '" +
                                input::printable(text, 40) + "'");
  }
  if (!(value >= kMinSpeed && value <= kMaxSpeed)) {
    throw std::invalid_argument("--speed: must be in [" + input::number(kMinSpeed) + ", " +
                                input::number(kMaxSpeed) + "] or \"max\", got " +
                                input::number(value));
  }
  return value;
}

Pacer::Pacer(std::optional<double> speed, std::chrono::milliseconds max_lag)
    : speed_(speed), max_lag_(max_lag) {
  if (speed_ && !(*speed_ > 0.0 && std::isfinite(*speed_))) {
    throw std::invalid_argument("speed must be positive");
  }
}

void Pacer::start(double sim_time, Clock::time_point now) {
  anchor_sim_ = sim_time;
  anchor_wall_ = now;
}

Pacer::Clock::time_point Pacer::due(double sim_time) const {
  if (!speed_) return Clock::now();
  const double wall_s = (sim_time - anchor_sim_) / *speed_;
  return anchor_wall_ +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wall_s));
}

bool Pacer::wait_until_due(double sim_time, const std::function<bool()>& stop) {
  if (!speed_) return !stop();
  const auto target = due(sim_time);
  auto now = Clock::now();
  if (now - target > max_lag_) {
    // Too far behind (the machine stalled): carry on from here at the asked speed.
    start(sim_time, now);
    ++resets_;
    return !stop();
  }
  while (now < target) {
    if (stop()) return false;
    const auto slice = std::min<Clock::duration>(target - now, std::chrono::milliseconds(10));
    std::this_thread::sleep_for(slice);
    now = Clock::now();
  }
  return !stop();
}

}  // namespace duo::sim
