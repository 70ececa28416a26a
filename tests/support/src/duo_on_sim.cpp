#include "duo/test/duo_on_sim.hpp"

#include <signal.h>
#include <unistd.h>

#include <stdexcept>

#include "duo/test/wait.hpp"

namespace duo::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

DuoOnSim::DuoOnSim(const std::string& name, const DuoOnSimOptions& options)
    : dir_(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))),
      dom_(std::to_string(domain_.id())) {
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  std::vector<std::string> sim = {
      bin("duo-sim"), options.scenario.string(), "--pty-dir", (dir_ / "pty").string(),
      "--trace",      trace().string(),          "--domain",  dom_};
  if (options.localizers) sim.push_back("--no-pose");
  sim_ = std::make_unique<Process>(sim);
  if (!wait_until([&] { return sim_->out().find("ready") != std::string::npos; }, 30s)) {
    throw std::runtime_error("duo-sim not ready: " + sim_->err());
  }
  sim_ready_wall_ = wall_now();
  if (options.planner) {
    stack_.emplace_back("planner", std::make_unique<Process>(std::vector<std::string>{
                                       bin("duo-planner"), "--domain", dom_}));
  }
  for (const std::string robot : {"left", "right"}) {
    if (robot == "left" || options.right_bridge) {
      stack_.emplace_back("bridge-" + robot,
                          std::make_unique<Process>(std::vector<std::string>{
                              bin("duo-bridge"), "--robot", robot, "--port",
                              (dir_ / "pty" / robot).string(), "--domain", dom_}));
    }
    if (options.controllers) {
      std::vector<std::string> argv = {bin("duo-controller"), "--robot", robot, "--domain", dom_};
      argv.insert(argv.end(), options.controller_args.begin(), options.controller_args.end());
      stack_.emplace_back(
          "controller-" + robot,
          std::make_unique<Process>(argv, robot == "right" ? options.right_controller_env
                                                           : std::map<std::string, std::string>{}));
    }
    if (options.localizers) {
      stack_.emplace_back("localizer-" + robot,
                          std::make_unique<Process>(std::vector<std::string>{
                              bin("duo-localizer"), "--robot", robot, "--port",
                              (dir_ / "pty" / (robot + "-lidar")).string(), "--scenario",
                              options.scenario.string(), "--domain", dom_}));
    }
  }
}

DuoOnSim::~DuoOnSim() {
  for (auto& [name, p] : stack_) p->signal(SIGTERM);
  for (auto& [name, p] : stack_) p->wait(10s);
  sim_->signal(SIGTERM);
  sim_->wait(10s);
  fs::remove_all(dir_);
}

RunResult DuoOnSim::duo(std::vector<std::string> args, std::chrono::seconds timeout) const {
  args.insert(args.begin(), bin("duo"));
  args.push_back("--domain");
  args.push_back(dom_);
  return run(args, timeout);
}

Process* DuoOnSim::bridge(const std::string& robot) {
  for (auto& [name, p] : stack_) {
    if (name == "bridge-" + robot) return p.get();
  }
  return nullptr;
}

std::string DuoOnSim::err_of_all() const {
  std::string out = "duo-sim:\n" + sim_->err();
  for (const auto& [name, p] : stack_) out += name + ":\n" + p->err();
  return out;
}

}  // namespace duo::test
