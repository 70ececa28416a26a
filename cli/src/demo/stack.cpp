#include "stack.hpp"

#include <fmt/format.h>

#include <utility>

#include "duo/common/dds_profile.hpp"
#include "duo/common/dds_security.hpp"
#include "duo/common/log.hpp"
#include "duo/services/time.hpp"

namespace duo::cli::demo {
namespace fs = std::filesystem;

Stack::Stack(fs::path bin_dir, fs::path out_dir, int domain)
    : bin_dir_(std::move(bin_dir)), out_dir_(std::move(out_dir)), domain_(std::to_string(domain)) {}

Stack::~Stack() { stop(std::chrono::seconds(5)); }

ChildProcess& Stack::start(const std::string& name, std::vector<std::string> args,
                           ChildProcess::LineHandler on_stdout, int realtime_priority) {
  args.push_back("--domain");
  args.push_back(domain_);
  // The demo's DDS profile, wherever it came from, is its programs' too.
  if (const auto profile = app::dds_profile()) {
    args.push_back("--dds-profile");
    args.push_back(profile->path);
  }
  // So is its keystore (each program under its role's identity), or security off: explicitly,
  // so that a machine file turning it on cannot give the stack half of it.
  const auto security = app::dds_security();
  args.push_back("--security");
  args.push_back(security ? security->keystore : app::kSecurityOff);
  const fs::path log_file = out_dir_ / "logs" / (name + ".log");
  children_.push_back(std::make_unique<ChildProcess>(name, std::move(args), log_file,
                                                     std::move(on_stdout), realtime_priority));
  log::get("demo")->info(
      "started {} (pid {}{}), log {}", name, children_.back()->pid(),
      realtime_priority > 0 ? fmt::format(", SCHED_FIFO {}", realtime_priority) : "",
      log_file.string());
  return *children_.back();
}

void Stack::start_planner() { start("planner", {(bin_dir_ / "duo-planner").string()}); }

void Stack::start_sim(const fs::path& scenario, double net_length, bool truth_pose) {
  std::vector<std::string> args{(bin_dir_ / "duo-sim").string(),
                                fs::absolute(scenario).string(),
                                "--net-length",
                                fmt::format("{:.17g}", net_length),
                                "--pty-dir",
                                (out_dir_ / "pty").string(),
                                "--trace",
                                trace_file().string(),
                                "--speed",
                                "1"};
  if (!truth_pose) args.emplace_back("--no-pose");
  start("sim", std::move(args), [this](const std::string& line) {
    sim_output_.on_line(line, services::to_seconds(services::now_stamp()));
  });
}

void Stack::start_robot(const std::string& robot, const std::string& port,
                        const std::string& controller, double net_length) {
  const int priority = robot_priority();
  start("bridge-" + robot, {(bin_dir_ / "duo-bridge").string(), "--robot", robot, "--port", port},
        {}, priority);
  start("controller-" + robot,
        {(bin_dir_ / "duo-controller").string(), "--robot", robot, "--controller", controller,
         "--net-length", fmt::format("{:.17g}", net_length)},
        {}, priority);
}

void Stack::start_localizer(const std::string& robot, const fs::path& scenario) {
  start("localizer-" + robot,
        {(bin_dir_ / "duo-localizer").string(), "--robot", robot, "--port",
         (out_dir_ / "pty" / (robot + "-lidar")).string(), "--scenario",
         fs::absolute(scenario).string()},
        {}, robot_priority());
}

int Stack::robot_priority() {
  if (realtime_allowed()) return kRobotPriority;
  static bool warned = false;
  if (!std::exchange(warned, true)) {
    log::get("demo")->warn(
        "SCHED_FIFO refused: the bridges and controllers run with normal scheduling, so on a "
        "busy machine the bridges may lose their servos for 50 ms at a time");
  }
  return 0;
}

std::optional<std::string> Stack::first_ended() {
  for (auto& c : children_) {
    if (!c->running()) return fmt::format("{} exited with code {}", c->name(), c->exit()->code);
  }
  return std::nullopt;
}

bool Stack::sim_running() { return running("sim"); }

bool Stack::running(const std::string& name) {
  for (auto& c : children_) {
    if (c->name() == name) return c->running();
  }
  return false;
}

void Stack::stop(std::chrono::milliseconds grace) {
  std::vector<ChildProcess*> order;
  for (const char* prefix : {"controller-", "localizer-", "bridge-", "sim", "planner"}) {
    for (auto& c : children_) {
      if (c->name().rfind(prefix, 0) == 0) order.push_back(c.get());
    }
  }
  stop_all(order, grace);
  remove_dangling_links(out_dir_ / "pty");
}

void Stack::remove_dangling_links(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_symlink(ec) && !fs::exists(entry.path(), ec)) {
      log::get("demo")->warn("removing {}: a pty link the simulator left behind",
                             entry.path().string());
      fs::remove(entry.path(), ec);
    }
  }
  if (fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

std::vector<duo::mission::ProcessRecord> Stack::records() const {
  std::vector<duo::mission::ProcessRecord> out;
  for (const auto& c : children_) {
    const auto& e = c->exit();
    out.push_back({c->name(), e ? e->code : -1, e ? e->max_rss_mb : 0.0});
  }
  return out;
}

}  // namespace duo::cli::demo
