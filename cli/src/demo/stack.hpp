#pragma once
// The processes of one demo run, each its own program on the demo's DDS domain: the planning
// service, the simulator, and per robot a hardware bridge and a controller agent. Logs go to
// <out>/logs/<name>.log.

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "duo/mission/report.hpp"
#include "sim_output.hpp"

namespace duo::cli::demo {

class Stack {
 public:
  Stack(std::filesystem::path bin_dir, std::filesystem::path out_dir, int domain);
  ~Stack();  // stops whatever is still running
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  void start_planner();
  //! duo-sim at real time with its ptys in <out>/pty and its trace in <out>/trace.jsonl;
  //! `truth_pose`: it publishes each robot's /duo/<robot>/pose (else the localisers do).
  void start_sim(const std::filesystem::path& scenario, double net_length, bool truth_pose);
  //! A bridge on `port` and a controller agent for `robot`, each process under SCHED_FIFO
  //! kRobotPriority where the system allows it (one warning when not).
  //! `net_length`: the net the agents report they carry (the plan's, as the simulator's).
  void start_robot(const std::string& robot, const std::string& port, const std::string& controller,
                   double net_length);

  //! duo-localizer for `robot` on the simulator's scanner <out>/pty/<robot>-lidar, on the
  //! scenario's map from its start pose.
  void start_localizer(const std::string& robot, const std::filesystem::path& scenario);

  const SimOutput& sim_output() const { return sim_output_; }
  std::filesystem::path trace_file() const { return out_dir_ / "trace.jsonl"; }

  //! The first started process that has ended, if any (name and exit code).
  std::optional<std::string> first_ended();
  bool sim_running();
  //! Whether the process started as `name` (e.g. "bridge-left") is still running.
  bool running(const std::string& name);

  //! Stops the processes one by one, each SIGTERM then SIGKILL after `grace` before the next:
  //! controllers, localisers (their scanners' motors stop), bridges (they release the wheels over
  //! the simulator's still open ptys), the simulator (it removes its pty links), the planner. Links
  //! a killed simulator left behind are removed.
  void stop(std::chrono::milliseconds grace);
  //! Name, exit code and peak RSS of every process started, in start order.
  std::vector<duo::mission::ProcessRecord> records() const;

 private:
  ChildProcess& start(const std::string& name, std::vector<std::string> args,
                      ChildProcess::LineHandler on_stdout = {}, int realtime_priority = 0);
  static void remove_dangling_links(const std::filesystem::path& dir);

  //! As deploy/systemd/duo-controller@.service runs the agent (CPUSchedulingPolicy=fifo, 30):
  //! a process's DDS and publishing threads at normal priority hold locks its real-time loop
  //! then waits for on a busy machine (the bridge's cycle thread runs at its own 40, the
  //! simulator's servos at 45).
  static constexpr int kRobotPriority = 30;
  int robot_priority();

  std::filesystem::path bin_dir_, out_dir_;
  std::string domain_;
  SimOutput sim_output_;
  std::vector<std::unique_ptr<ChildProcess>> children_;  // in start order
};

}  // namespace duo::cli::demo
