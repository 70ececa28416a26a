#pragma once
// The identities of a TetherDuo keystore and what each may publish and subscribe: least
// privilege, one grant per process role, derived from the programs' own endpoints (roles.cpp).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace duo::security {

//! DDS topic names (rt/duo/left/pose, rq/duo/planRequest, rr/duo/planReply,
//! ros_discovery_info) or fnmatch patterns of them (rt/duo/*), as a permissions document lists
//! them. Fast DDS 2.9.1 matches without FNM_PATHNAME: `*` crosses '/'.
struct Grant {
  std::vector<std::string> publish, subscribe;
};

//! planner, operator, monitor, sim, controller-left, controller-right, bridge-left,
//! bridge-right, localiser-left, localiser-right.
std::vector<std::string> standard_identities();

//! The grant of one of standard_identities(); nullopt for any other name.
std::optional<Grant> standard_grant(std::string_view role);

//! "" when `name` may name an identity ([a-z][a-z0-9-]{0,62}: a certificate's CN, a directory
//! and a permissions grant without escaping); else what is wrong, one phrase.
std::string identity_problem(std::string_view name);

//! The identity a program uses by default: its role ("controller", "left" -> "controller-left";
//! "operator", "" -> "operator").
std::string default_identity(std::string_view role, std::string_view robot = {});

}  // namespace duo::security
