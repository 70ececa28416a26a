// duo status [--watch] [--wait SECONDS]: one screen for the whole duo (docs/operations.md,
// "duo status"). Read-only: a hidden node subscribes to each robot's bridge, controller and
// localiser status, /duo/mission, /duo/planner/status and /duo/plan/progress (taken in by the
// mission client's status_intake), asks each bridge's and controller's clock service for its
// offset, and looks in discovery for the planning service. The screen itself is
// status/status_board.*.

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <future>
#include <iostream>
#include <mutex>

#include "command.hpp"
#include "duo/mission/rules.hpp"
#include "duo/services/clock_sync.hpp"
#include "duo/services/node.hpp"
#include "mission/monitor.hpp"
#include "mission/status_intake.hpp"
#include "status/status_board.hpp"

namespace duo::cli {
namespace {

using namespace std::chrono_literals;
using services::QosProfile;

struct StatusArgs {
  bool watch{false};
  double wait{2.0};  // [s] the listening window without --watch
};

//! The robots of the duo, as `duo mission` names them.
std::vector<std::string> robot_names() {
  return {duo::mission::robot_name(true), duo::mission::robot_name(false)};
}

//! The subscriptions, and what they heard so far.
class Listener {
 public:
  explicit Listener(int domain) : node_("_duo_status", "/duo", domain) {
    for (const auto& robot : robot_names()) {
      input_.robots.emplace_back(robot, duo::mission::RobotView{});
      const std::size_t i = input_.robots.size() - 1;
      subs_.push_back(node_.create_subscription<duo_msgs::msg::BridgeStatus>(
          "/duo/" + robot + "/bridge_status", QosProfile::reliable(1),
          [this, i, robot](const duo_msgs::msg::BridgeStatus& m) {
            const double now = mission::steady_now();
            std::lock_guard lock(mutex_);
            mission::take_bridge_status(m, robot, input_.robots[i].second, now);
          }));
      subs_.push_back(node_.create_subscription<duo_msgs::msg::ControllerStatus>(
          "/duo/" + robot + "/controller_status", QosProfile::reliable(1),
          [this, i, robot](const duo_msgs::msg::ControllerStatus& m) {
            const double now = mission::steady_now();
            std::lock_guard lock(mutex_);
            mission::take_controller_status(m, robot, input_.robots[i].second, now);
          }));
      subs_.push_back(node_.create_subscription<duo_msgs::msg::LocalizerStatus>(
          "/duo/" + robot + "/localizer_status", QosProfile::reliable(1),
          [this, i](const duo_msgs::msg::LocalizerStatus& m) {
            const double now = mission::steady_now();
            std::lock_guard lock(mutex_);
            mission::take_localizer_status(m, input_.robots[i].second, now);
          }));
    }
    subs_.push_back(node_.create_subscription<duo_msgs::msg::MissionState>(
        "/duo/mission", QosProfile::latched(1), [this](const duo_msgs::msg::MissionState& m) {
          auto p = mission::mission_progress_of(m);
          const double now = mission::steady_now();
          std::lock_guard lock(mutex_);
          input_.mission = std::move(p);
          input_.mission_heard = now;
        }));
    subs_.push_back(node_.create_subscription<duo_msgs::msg::PlanProgress>(
        "/duo/plan/progress", QosProfile::reliable(10),
        [this](const duo_msgs::msg::PlanProgress& m) {
          status::PlanProgressView p{m.request_id(), m.stage(), m.iteration(), m.cost(),
                                     m.elapsed()};
          const double now = mission::steady_now();
          std::lock_guard lock(mutex_);
          input_.planner.progress = std::move(p);
          input_.planner.progress_heard = now;
        }));
    subs_.push_back(node_.create_subscription<duo_msgs::msg::PlannerStatus>(
        "/duo/planner/status", QosProfile::reliable(1),
        [this](const duo_msgs::msg::PlannerStatus& m) {
          status::PlannerLoadView l{
              m.workers(), m.running(),  m.queued(),          m.queue_limit(),  m.accepted(),
              m.refused(), m.finished(), m.last_request_id(), m.last_outcome(), m.last_seconds()};
          const double now = mission::steady_now();
          std::lock_guard lock(mutex_);
          input_.planner.load = std::move(l);
          input_.planner.load_heard = now;
        }));
    input_.clock_tolerance = duo::mission::MissionRules{}.clock_tolerance;
  }

  int domain() const { return node_.domain_id(); }

  //! Asks every bridge's and controller's ~/clock at once (as `duo mission run`'s preflight);
  //! the answers are taken by take_clocks() once all have come or timed out.
  void ask_clocks(std::chrono::milliseconds timeout) {
    if (!asked_.empty()) return;
    constexpr int kExchanges = 8;
    for (const auto& robot : robot_names()) {
      for (const char* agent : {"bridge", "controller"}) {
        const std::string service = fmt::format("/duo/{}/{}/clock", robot, agent);
        asked_.emplace_back(fmt::format("{}-{}", agent, robot),
                            std::async(std::launch::async, [this, service, timeout] {
                              return services::estimate_clock_offset(node_, service, kExchanges,
                                                                     timeout);
                            }));
      }
    }
  }
  bool asking_clocks() const { return !asked_.empty(); }
  //! Takes the clock answers when every one is in (`block`: waits for them); false if not yet.
  bool take_clocks(bool block) {
    if (asked_.empty()) return false;
    for (auto& [agent, estimate] : asked_) {
      if (!block && estimate.wait_for(0s) != std::future_status::ready) return false;
    }
    std::vector<duo::mission::ClockReading> readings;
    for (auto& [agent, estimate] : asked_) {
      readings.push_back(mission::clock_reading_of(agent, estimate.get()));
    }
    asked_.clear();
    std::lock_guard lock(mutex_);
    input_.clocks = std::move(readings);
    return true;
  }

  status::Screen screen() {
    std::vector<std::string> servers;
    const std::string request = services::service_request_topic("/duo/plan");
    for (const auto& e : node_.graph().endpoints) {
      if (e.topic != request || e.writer) continue;  // a server reads the requests
      if (std::find(servers.begin(), servers.end(), e.participant) == servers.end()) {
        servers.push_back(e.participant);
      }
    }
    std::lock_guard lock(mutex_);
    status::StatusInput in = input_;
    in.planner.servers = std::move(servers);
    in.now = mission::steady_now();
    return status::render(in);
  }

 private:
  services::Node node_;
  std::mutex mutex_;
  status::StatusInput input_;
  std::vector<std::shared_ptr<void>> subs_;
  std::vector<std::pair<std::string, std::future<services::ClockEstimate>>> asked_;
};

void print_lines(const status::Screen& s) {
  for (const auto& line : s.lines) std::cout << line << "\n";
}

std::string wall_time() { return fmt::format("{:%H:%M:%S}", fmt::localtime(std::time(nullptr))); }

int run_status(const StatusArgs& args, const app::CommonOptions& common) {
  app::install_signal_handlers();
  Listener listener(app::resolve_domain(common.domain));
  if (!args.watch) {
    const auto window = std::chrono::milliseconds(static_cast<long>(args.wait * 1000));
    listener.ask_clocks(window);
    app::wait_for_shutdown(window);
    listener.take_clocks(true);
    const status::Screen s = listener.screen();
    std::cout << fmt::format("duo status on domain {}, heard over {:g} s\n", listener.domain(),
                             args.wait);
    print_lines(s);
    std::cout << std::flush;
    return s.problems.empty() ? app::kExitOk : app::kExitFailed;
  }
  // In a terminal: the screen redrawn in place; else one block a second, for a log.
  const bool tty = ::isatty(STDOUT_FILENO) == 1;
  using Clock = std::chrono::steady_clock;
  constexpr auto kClockEvery = 10s;  // clock offsets change slowly; each asking costs discovery
  auto next_clocks = Clock::now();
  auto next = Clock::now() + 1s;
  while (!app::wait_for_shutdown(
      std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()))) {
    next += 1s;
    listener.take_clocks(false);
    if (!listener.asking_clocks() && Clock::now() >= next_clocks) {
      listener.ask_clocks(2s);
      next_clocks = Clock::now() + kClockEvery;
    }
    const status::Screen s = listener.screen();
    const std::string head =
        fmt::format("duo status on domain {} at {}", listener.domain(), wall_time());
    if (tty) {
      std::cout << "\x1b[H\x1b[2J" << head << "  (Ctrl-C to end)\n";
    } else {
      std::cout << "--- " << head << "\n";
    }
    print_lines(s);
    if (!tty) std::cout << "\n";
    std::cout << std::flush;
  }
  listener.take_clocks(true);  // the askers end within their timeout
  return app::kExitOk;
}

}  // namespace

Command add_status_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<StatusArgs>();
  CLI::App* app = duo.add_subcommand(
      "status", "One screen for the whole duo: bridges, controllers, localisers, planner, mission");
  app->add_flag("--watch", args->watch,
                "Redraw once a second until Ctrl-C (plain blocks when not a terminal)");
  app->add_option("--wait", args->wait, "Seconds to listen before printing (without --watch)")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  return {app, [args, &common] { return run_status(*args, common); }};
}

}  // namespace duo::cli
