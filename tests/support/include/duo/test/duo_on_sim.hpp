#pragma once
// The duo as the Pis' units start it, each program its own process on a test domain: duo-sim on
// a scenario, a duo-bridge per robot on the simulator's pty, a duo-controller per robot, and
// when asked a duo-localizer per robot on the simulated scanner and the planning service.
// Used by the tests of `duo mission`, `duo status` and `duo node`.

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"

namespace duo::test {

struct DuoOnSimOptions {
  std::filesystem::path scenario;  // the scenario duo-sim runs
  bool right_bridge{true};
  bool controllers{true};
  std::vector<std::string> controller_args;  // added to each duo-controller's, e.g. --net-length
  std::map<std::string, std::string> right_controller_env;  // e.g. a shifted clock
  bool localizers{false};  // then duo-sim publishes no true pose (--no-pose): theirs is the pose
  bool planner{false};
};

class DuoOnSim {
 public:
  //! Starts duo-sim and waits (30 s) for its "ready", then the bridges and controllers, without
  //! waiting for them. Throws std::runtime_error with duo-sim's stderr when it is not ready.
  DuoOnSim(const std::string& name, const DuoOnSimOptions& options);
  //! SIGTERM to every program, each waited for (10 s).
  ~DuoOnSim();
  DuoOnSim(const DuoOnSim&) = delete;
  DuoOnSim& operator=(const DuoOnSim&) = delete;

  //! `duo ARGS... --domain N` to its end.
  RunResult duo(std::vector<std::string> args,
                std::chrono::seconds timeout = std::chrono::seconds(120)) const;
  //! `robot`'s bridge process; nullptr when it was not started.
  Process* bridge(const std::string& robot);
  //! Every program's stderr, named, for a failure's message.
  std::string err_of_all() const;

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path trace() const { return dir_ / "trace.jsonl"; }
  //! The wall clock [s since the epoch] when duo-sim said ready (its trace's time 0, nearly).
  double sim_ready_wall() const { return sim_ready_wall_; }
  int domain() const { return domain_.id(); }

 private:
  DomainLease domain_;
  std::filesystem::path dir_;
  std::string dom_;
  std::unique_ptr<Process> sim_;
  std::vector<std::pair<std::string, std::unique_ptr<Process>>> stack_;  // "bridge-left", ...
  double sim_ready_wall_{0};
};

}  // namespace duo::test
