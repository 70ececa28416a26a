#include "duo/controller/agent_config.hpp"

#include <stdexcept>

namespace duo::controller {

std::string AgentConfig::partner_name() const {
  if (!controller.partner.empty()) return controller.partner;
  if (robot == "left") return "right";
  if (robot == "right") return "left";
  throw std::invalid_argument("controller.partner must be set for robot '" + robot +
                              "' (only left and right have a default partner)");
}

void AgentConfig::check_names() const {
  if (robot.empty()) throw std::invalid_argument("--robot is required");
  if (partner_name() == robot) {
    throw std::invalid_argument("controller.partner must differ from the robot ('" + robot + "')");
  }
}

RobotParams AgentConfig::model_of(const duo::RobotDescription& description) const {
  return robot_params(description, controller.point_offset);
}

KnownPlant AgentConfig::known_plant(const duo::RobotDescription& description) const {
  KnownPlant plant;
  plant.model = model_of(description);
  plant.gains = tracking;
  plant.torque_limit = description.torque_limit;
  return plant;
}

MracConfig AgentConfig::mrac_config(const duo::RobotDescription& description) const {
  MracConfig c;
  static_cast<KnownPlant&>(c) = known_plant(description);
  static_cast<MracGains&>(c) = mrac;
  return c;
}

ModelBasedConfig AgentConfig::model_based_config(const duo::RobotDescription& description) const {
  ModelBasedConfig c;
  static_cast<KnownPlant&>(c) = known_plant(description);
  static_cast<ModelBasedGains&>(c) = model;
  return c;
}

}  // namespace duo::controller
