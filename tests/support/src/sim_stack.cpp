#include "duo/test/sim_stack.hpp"

#include <unistd.h>

#include <csignal>
#include <stdexcept>

#include "duo/test/wait.hpp"

#ifndef DUO_SOURCE_DIR
#error "DUO_SOURCE_DIR must be defined by the build"
#endif

namespace duo::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

SimStack::SimStack(const std::string& name, SimStackOptions options)
    : dir_(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
  if (options.scenario.empty())
    options.scenario = fs::path(DUO_SOURCE_DIR) / "scenarios/open-3.yaml";
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  const fs::path pty = dir_ / "pty";
  std::vector<std::string> sim = {bin("duo-sim"), options.scenario.string(), "--pty-dir",
                                  pty.string()};
  if (options.localizers) sim.push_back("--no-pose");
  programs_.emplace_back("sim", std::make_unique<Process>(with_domain(sim)));
  Process& simulator = *programs_.back().second;
  ready_ = wait_until([&] { return simulator.out().find("ready") != std::string::npos; }, 30s);
  if (!ready_) return;
  if (options.planner) {
    programs_.emplace_back("planner", std::make_unique<Process>(with_domain({bin("duo-planner")})));
  }
  for (const std::string robot : {"left", "right"}) {
    programs_.emplace_back(
        "bridge-" + robot,
        std::make_unique<Process>(
            with_domain({bin("duo-bridge"), "--robot", robot, "--port", (pty / robot).string()})));
    if (options.controllers) {
      programs_.emplace_back(
          "controller-" + robot,
          std::make_unique<Process>(with_domain({bin("duo-controller"), "--robot", robot})));
    }
    if (options.localizers) {
      programs_.emplace_back(
          "localizer-" + robot,
          std::make_unique<Process>(with_domain({bin("duo-localizer"), "--robot", robot, "--port",
                                                 (pty / (robot + "-lidar")).string(), "--scenario",
                                                 options.scenario.string()})));
    }
  }
}

SimStack::~SimStack() {
  // The robots' programs before the simulator, whose ptys they hold open.
  for (auto it = programs_.rbegin(); it != programs_.rend(); ++it) it->second->signal(SIGTERM);
  for (auto it = programs_.rbegin(); it != programs_.rend(); ++it) it->second->wait(10s);
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::vector<std::string> SimStack::with_domain(std::vector<std::string> argv) const {
  argv.insert(argv.end(), {"--domain", std::to_string(domain_.id())});
  return argv;
}

RunResult SimStack::duo(std::vector<std::string> args, std::chrono::milliseconds timeout) const {
  args.insert(args.begin(), bin("duo"));
  return run(with_domain(std::move(args)), timeout);
}

Process& SimStack::program(const std::string& role) {
  for (auto& [r, p] : programs_) {
    if (r == role) return *p;
  }
  throw std::invalid_argument("no program " + role + " in this stack");
}

std::vector<std::string> SimStack::roles() const {
  std::vector<std::string> out;
  for (const auto& [r, p] : programs_) out.push_back(r);
  return out;
}

std::string SimStack::logs() const {
  std::string out;
  for (const auto& [r, p] : programs_) out += "\n--- " + r + " stderr\n" + p->err();
  return out;
}

}  // namespace duo::test
