#pragma once
// The demo's DDS side: what the bridges, controllers and simulator say (bridge_status,
// controller_status, /duo/sim/objects), and what the demo says (/duo/plan, /duo/mission,
// /duo/stop). Callbacks run on DDS threads; everything here is read through snapshots.

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "duo/core/plan.hpp"

namespace duo::cli::demo {

struct RobotView {
  std::optional<std::string> bridge_state;      // last bridge_status state
  std::string bridge_reason;
  std::optional<std::string> controller_state;  // last controller_status state
  std::string controller_reason;
  unsigned plan_id{0};
  double tracking_error{0};
  double tracking_error_rms{0};
  double tracking_error_max{0};
};

struct MonitorSnapshot {
  RobotView left, right;
  int objects_total{0};
  int objects_in_net{0};
  bool objects_seen{false};
};

struct MissionReport {
  std::string scenario;
  std::string state;  // planning | starting | executing | done | failed | aborted
  std::string message;
  unsigned plan_id{0};
  double elapsed{0};
  double progress{0};
  int objects_total{0};
  int objects_in_net{0};
};

class MissionMonitor {
 public:
  //! Joins `domain` as node /duo/demo and subscribes. Throws on a DDS failure.
  explicit MissionMonitor(int domain);
  ~MissionMonitor();
  MissionMonitor(const MissionMonitor&) = delete;
  MissionMonitor& operator=(const MissionMonitor&) = delete;

  MonitorSnapshot snapshot() const;

  //! Publishes the plan on /duo/plan (latched) for robots "left" and "right", starting at
  //! the wall-clock instant `start_time` [s since the epoch].
  void publish_plan(const core::Plan& plan, unsigned plan_id, double start_time);
  void publish_mission(const MissionReport& m);
  //! Engages a stop on /duo/stop: bridges zero the wheels, controllers go to `stopped`.
  void publish_stop(const std::string& why);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duo::cli::demo
