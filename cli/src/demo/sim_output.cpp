#include "sim_output.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

namespace duo::cli::demo {

void SimOutput::on_line(const std::string& line, double wall_now) {
  std::lock_guard lock(mutex_);
  const bool servos = line.rfind("pty ", 0) == 0;
  if (servos || line.rfind("lidar ", 0) == 0) {
    std::istringstream in(line.substr(line.find(' ') + 1));
    std::string robot, device, link;
    in >> robot >> device >> link;
    if (robot.empty() || device.empty()) {
      if (state_.bad_line.empty()) state_.bad_line = line;
      return;
    }
    (servos ? state_.ports : state_.lidar_ports)[robot] = link.empty() ? device : link;
  } else if (line == "ready") {
    state_.ready = true;
    state_.ready_wall = wall_now;
  } else if (line.rfind("summary ", 0) == 0) {
    try {
      const auto j = nlohmann::json::parse(line.substr(8));
      const auto& c = j.at("contacts");
      state_.summary =
          SimContacts{c.at("robot_robot").get<int>(), c.at("robot_obstacle").get<int>(),
                      c.at("robot_object").get<int>()};
    } catch (const nlohmann::json::exception&) {
      if (state_.bad_line.empty()) state_.bad_line = line;
    }
  }
  // Anything else on stdout is not part of the contract and is only logged.
}

SimOutputState SimOutput::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

}  // namespace duo::cli::demo
