#pragma once
// The mission client's DDS side: what the bridges, controllers, localisers and the simulator
// say (bridge_status, controller_status, /duo/<robot>/pose, /duo/stop, /duo/sim/objects), and
// what the client says (/duo/plan, /duo/mission, /duo/stop). Callbacks run on DDS threads;
// everything here is read through snapshots (duo::mission::MonitorSnapshot).

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"
#include "duo/mission/phase.hpp"
#include "duo/mission/preflight.hpp"
#include "duo/mission/robot_view.hpp"

namespace duo::services {
class Node;
}

namespace duo::cli::mission {

using duo::mission::MissionProgress;
using duo::mission::MonitorSnapshot;
using duo::mission::PoseSample;
using duo::mission::RobotView;

//! A /duo/stop someone engaged or released, as heard.
struct HeardStop {
  std::string who, why;
  bool engage{false};
  double heard{0};  // steady clock [s]
};

//! Steady-clock seconds, the time base of every `*_heard` and `taken`.
double steady_now();

class MissionMonitor {
 public:
  //! Joins `domain` as node `name` in namespace /duo and subscribes. Throws on a DDS failure.
  MissionMonitor(int domain, const std::string& name);
  ~MissionMonitor();
  MissionMonitor(const MissionMonitor&) = delete;
  MissionMonitor& operator=(const MissionMonitor&) = delete;

  MonitorSnapshot snapshot() const;
  //! Waits until `ready` holds for a snapshot (checked on every status that arrives, and at
  //! least every 50 ms) or `deadline`; true when it held. Not cut short by SIGINT: the stop
  //! waits on it.
  bool wait_until(const std::function<bool(const MonitorSnapshot&)>& ready,
                  std::chrono::steady_clock::time_point deadline) const;

  //! Keeps every pose and every controller's estimates from now on (for the report),
  //! forgetting those before.
  void start_pose_log();
  //! The poses kept since start_pose_log(), of one robot, in stamp order.
  std::vector<PoseSample> pose_log(bool left) const;
  //! The controller's estimates kept since start_pose_log(), of one robot, as they came.
  std::vector<duo::mission::EstimateSample> estimate_log(bool left) const;
  //! The latest /duo/sim/objects positions (empty where no simulator publishes them).
  std::vector<core::Vec2> objects() const;
  //! Stops engaged by anyone but this node since `since` (steady clock [s]).
  std::optional<HeardStop> stop_heard_since(double since) const;

  //! Each agent's clock offset from ours, estimated over its clock service.
  std::vector<duo::mission::ClockReading> read_clocks(std::chrono::milliseconds timeout);

  //! Publishes the plan on /duo/plan (latched) for robots "left" and "right", starting at
  //! the wall-clock instant `start_time` [s since the epoch].
  void publish_plan(const core::Plan& plan, unsigned plan_id, double start_time);
  void publish_mission(const MissionProgress& m);
  //! Engages a stop on /duo/stop for every robot: bridges zero the wheels, controllers go to
  //! `stopped`, until `duo stop --release`.
  void publish_stop(const std::string& why);

  services::Node& node();
  const std::string& who() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duo::cli::mission
