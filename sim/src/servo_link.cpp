#include "duo/sim/servo_link.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "duo/hardware_bridge/control_table.hpp"
#include "duo/sim/realtime_threads.hpp"

namespace duo::sim {

ServoLink::ServoLink(Side side, std::shared_ptr<SimClock> clock, const ServoLinkOptions& options)
    : side_(side), clock_(std::move(clock)), options_(options) {
  for (const WheelServo& w : {options.left, options.right}) {
    if (w.mounting != 1 && w.mounting != -1) {
      throw std::invalid_argument("servo " + std::to_string(w.id) + ": mounting must be +1 or -1");
    }
  }
  hardware_bridge::EmulatedBusOptions bus;
  // The emulator's torque constant is the robot's: the torque the bridge commands comes out.
  bus.servos = {hardware_bridge::EmulatedServoOptions{.id = options.left.id,
                                                      .torque_constant = options.torque_constant},
                hardware_bridge::EmulatedServoOptions{.id = options.right.id,
                                                      .torque_constant = options.torque_constant}};
  bus.link = options.link;
  bus.clock = clock_;
  // Nobody reads the simulator's packet record: not keeping it spares every request a copy.
  bus.record_limit = 0;
  bus.on_serve_start = [priority = options.realtime_priority, side] {
    enter_realtime(priority, std::string(to_string(side)) + " servos");
  };
  bus_ = std::make_unique<hardware_bridge::EmulatedBus>(std::move(bus));
}

void ServoLink::apply_torques(World& world) {
  const auto now = clock_->now();
  const double left = options_.left.mounting * bus_->servo(options_.left.id).output_torque(now);
  const double right = options_.right.mounting * bus_->servo(options_.right.id).output_torque(now);
  world.set_wheel_torques(side_, left, right);
}

void ServoLink::report_wheels(const World& world) {
  const RobotState s = world.robot(side_);
  const auto shaft = [](const WheelServo& w, const WheelState& wheel) {
    return hardware_bridge::ShaftState{w.mounting * wheel.angle, w.mounting * wheel.velocity};
  };
  bus_->servo(options_.left.id).set_shaft_state(shaft(options_.left, s.wheels[0]));
  bus_->servo(options_.right.id).set_shaft_state(shaft(options_.right, s.wheels[1]));
}

std::optional<std::string> ServoLink::driven(std::chrono::nanoseconds now) {
  namespace x = hardware_bridge::xm430;
  const std::array<std::pair<const char*, WheelServo>, 2> wheels{
      {{"left", options_.left}, {"right", options_.right}}};
  for (const auto& [wheel, w] : wheels) {
    auto& servo = bus_->servo(w.id);
    if (servo.output_torque(now) == 0.0) continue;
    const std::int32_t goal = servo.table_value(x::kGoalCurrent, 2);
    return fmt::format("the {} robot's {} wheel (servo {}) is driven: Goal Current {} ({:.1f} mA)",
                       to_string(side_), wheel, w.id, goal, goal * x::kCurrentUnitA * 1000.0);
  }
  return std::nullopt;
}

}  // namespace duo::sim
