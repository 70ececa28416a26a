#include "duo/common/robot_description.hpp"

namespace duo {

RobotDescription load_robot_description(const std::filesystem::path& file) {
  return config::read_file<RobotDescription>(file, "robot");
}

}  // namespace duo
