#pragma once
// The robots' programs on the simulator, each its own process on a test domain, as the Pis'
// units start them: duo-sim on a scenario, and per robot a duo-bridge on its wheels' pty, a
// duo-controller and (optionally) a duo-localizer on its scanner's pty; optionally the planning
// service. For tests of the tools that look at or command a running duo.

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"

namespace duo::test {

struct SimStackOptions {
  std::filesystem::path scenario;  // default: the repository's scenarios/open-3.yaml
  bool controllers{true};
  bool localizers{false};  // then the simulator publishes no true pose (--no-pose)
  bool planner{false};
};

class SimStack {
 public:
  //! Starts the simulator and waits until it is ready (a test failure if it is not within
  //! 30 s: ready() says so), then the other programs, without waiting for them.
  explicit SimStack(const std::string& name, SimStackOptions options = {});
  ~SimStack();
  SimStack(const SimStack&) = delete;
  SimStack& operator=(const SimStack&) = delete;

  bool ready() const { return ready_; }
  int domain() const { return domain_.id(); }
  //! `argv` with "--domain N" appended.
  std::vector<std::string> with_domain(std::vector<std::string> argv) const;
  //! `duo ARGS... --domain N`, run to its end.
  RunResult duo(std::vector<std::string> args,
                std::chrono::milliseconds timeout = std::chrono::seconds(60)) const;

  //! A program by its role: "sim", "planner", "bridge-left", "controller-right", ...
  Process& program(const std::string& role);
  //! The programs' roles, in start order.
  std::vector<std::string> roles() const;
  //! Every program's stderr, under its role, for a failure message.
  std::string logs() const;

 private:
  DomainLease domain_;
  std::filesystem::path dir_;
  bool ready_{false};
  std::vector<std::pair<std::string, std::unique_ptr<Process>>> programs_;  // sim first
};

}  // namespace duo::test
