#include "duo/security/roles.hpp"

#include <algorithm>
#include <array>

namespace duo::security {
namespace {

constexpr std::string_view kDiscovery = "ros_discovery_info";  // every participant's graph

//! One role's topics as its program creates them. "@" stands for the robot (left or right),
//! "%" for its partner. DDS names: topic T is "rt" + T; service S is "rq" + S + "Request"
//! (its requests) and "rr" + S + "Reply" (its replies).
struct RoleTable {
  std::string_view name;  // "controller" (per robot) or "planner"
  bool per_robot;
  std::array<std::string_view, 8> publish;
  std::array<std::string_view, 8> subscribe;
};

constexpr std::array<RoleTable, 7> kRoles{{
    // controller_agent/app/duo_controller.cpp (node /duo/@/controller): the stop relay, the
    // torque, its status, ~/clock served (ClockServer); reads the plan, both stop readers, pose,
    // odom or joint states (config velocity.source), the partner's controller_status.
    {"controller",
     true,
     {"rt/duo/@/wheel_torque", "rt/duo/@/controller_status", "rt/duo/stop",
      "rr/duo/@/controller/clockReply"},
     {"rt/duo/plan", "rt/duo/stop", "rt/duo/@/pose", "rt/duo/@/odom", "rt/duo/@/joint_states",
      "rt/duo/%/controller_status", "rq/duo/@/controller/clockRequest"}},
    // hardware_bridge/app/duo_bridge.cpp (node /duo/@/bridge): joint states, odom, its status,
    // the stop relay, ~/clock served; reads the torque and both stop readers.
    {"bridge",
     true,
     {"rt/duo/@/joint_states", "rt/duo/@/odom", "rt/duo/@/bridge_status", "rt/duo/stop",
      "rr/duo/@/bridge/clockReply"},
     {"rt/duo/@/wheel_torque", "rt/duo/stop", "rq/duo/@/bridge/clockRequest"}},
    // localizer/app/duo_localizer.cpp (node /duo/@/localizer): pose, pose_with_covariance,
    // scan, its status; reads odom, the partner's pose, the plan (its start when not given).
    {"localiser",
     true,
     {"rt/duo/@/pose", "rt/duo/@/pose_with_covariance", "rt/duo/@/scan",
      "rt/duo/@/localizer_status"},
     {"rt/duo/@/odom", "rt/duo/%/pose", "rt/duo/plan"}},
    // planner_service/app/main.cpp (node /duo/planner): progress, status, /duo/plan served;
    // reads the cancels.
    {"planner",
     false,
     {"rr/duo/planReply", "rt/duo/plan/progress", "rt/duo/planner/status"},
     {"rq/duo/planRequest", "rt/duo/plan/cancel"}},
    // sim/app/duo_sim.cpp (node /duo/sim): the truth poses and objects, and (unless --no-pose)
    // each robot's /duo/<robot>/pose, standing in for the localisers; /duo/sim/reset served.
    {"sim",
     false,
     {"rt/duo/sim/left/pose", "rt/duo/sim/right/pose", "rt/duo/sim/objects", "rt/duo/left/pose",
      "rt/duo/right/pose", "rr/duo/sim/resetReply"},
     {"rq/duo/sim/resetRequest"}},
    // duo (cli/src): the mission client (mission/monitor.cpp: plan, mission, stop), duo stop,
    // duo plan --remote (planner_service/app/src/remote_client.cpp: the cancels, /duo/plan
    // called), duo sim reset, the preflight's and duo status's clock requests; it reads
    // everything of ours (duo status, duo topic echo, duo record, the mission's monitor).
    {"operator",
     false,
     {"rt/duo/plan", "rt/duo/mission", "rt/duo/stop", "rt/duo/plan/cancel", "rq/duo/*"},
     {"rt/duo/*", "rr/duo/*"}},
    // A monitoring laptop (duo status, duo topic echo): reads everything of ours, writes only
    // the stop; no service requests (not even the clocks).
    {"monitor", false, {"rt/duo/stop"}, {"rt/duo/*", "rr/duo/*"}},
}};

constexpr std::array<std::string_view, 2> kRobots{"left", "right"};

std::string expand(std::string_view pattern, std::string_view robot, std::string_view partner) {
  std::string out;
  for (const char c : pattern) {
    if (c == '@') {
      out += robot;
    } else if (c == '%') {
      out += partner;
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::string> expand_all(const std::array<std::string_view, 8>& topics,
                                    std::string_view robot, std::string_view partner) {
  std::vector<std::string> out;
  for (const auto t : topics) {
    if (!t.empty()) out.push_back(expand(t, robot, partner));
  }
  out.emplace_back(kDiscovery);
  return out;
}

}  // namespace

std::vector<std::string> standard_identities() {
  std::vector<std::string> out;
  for (const auto& r : kRoles) {
    if (r.per_robot) continue;
    out.emplace_back(r.name);
  }
  for (const auto& r : kRoles) {
    if (!r.per_robot) continue;
    for (const auto robot : kRobots) out.push_back(std::string(r.name) + "-" + std::string(robot));
  }
  return out;
}

std::optional<Grant> standard_grant(std::string_view role) {
  for (const auto& r : kRoles) {
    if (!r.per_robot) {
      if (role != r.name) continue;
      return Grant{expand_all(r.publish, "", ""), expand_all(r.subscribe, "", "")};
    }
    for (std::size_t i = 0; i < kRobots.size(); ++i) {
      if (role != std::string(r.name) + "-" + std::string(kRobots[i])) continue;
      const auto robot = kRobots[i];
      const auto partner = kRobots[1 - i];
      return Grant{expand_all(r.publish, robot, partner), expand_all(r.subscribe, robot, partner)};
    }
  }
  return std::nullopt;
}

std::string identity_problem(std::string_view name) {
  if (name.empty()) return "an identity's name must not be empty";
  if (name.size() > 63) return "an identity's name has at most 63 characters";
  if (name[0] < 'a' || name[0] > 'z') return "an identity's name starts with a letter a-z";
  const bool ok = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
  if (!ok) return "an identity's name has only a-z, 0-9 and '-'";
  return {};
}

std::string default_identity(std::string_view role, std::string_view robot) {
  if (robot.empty()) return std::string(role);
  return std::string(role) + "-" + std::string(robot);
}

}  // namespace duo::security
