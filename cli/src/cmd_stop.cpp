// duo stop [--robot R] [--why TEXT] | --release: engages (or releases) the latched /duo/stop
// (docs/control.md, "The latched stop") and waits for each addressed bridge to confirm it on
// its bridge_status. Exit 0 when every one confirmed, 1 when one did not within 1 s (naming it
// and what it last said), 2 on bad usage.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

namespace duo::cli {
namespace {

using Clock = std::chrono::steady_clock;
using services::QosProfile;

//! How long the bridges have to confirm (issue 14): discovery included.
constexpr std::chrono::milliseconds kConfirmWithin{1000};
//! At most this long for the writer to match the bridges' readers before it writes anyway.
constexpr std::chrono::milliseconds kMatchWithin{500};

struct StopArgs {
  std::string robot;  // "": every robot
  std::string why;
  bool release{false};
};

//! What one addressed bridge said since the command went out.
struct Confirmation {
  std::optional<duo_msgs::msg::BridgeStatus> last;  // the last status heard (any time)
  bool confirmed{false};
};

//! Collects the bridges' statuses; confirmed once a status received after the command shows
//! the asked stop state.
class Confirmations {
 public:
  Confirmations(const std::vector<std::string>& robots, bool engaged) : engaged_(engaged) {
    for (const auto& r : robots) by_robot_[r];
  }
  void sent() {
    std::lock_guard lock(mutex_);
    sent_ = true;
  }
  void heard(const std::string& robot, const duo_msgs::msg::BridgeStatus& s) {
    {
      std::lock_guard lock(mutex_);
      auto& c = by_robot_[robot];
      c.last = s;
      if (sent_ && s.stop_engaged() == engaged_) c.confirmed = true;
    }
    changed_.notify_all();
  }
  //! True when every bridge confirmed before `deadline`.
  bool wait_until(Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    return changed_.wait_until(lock, deadline, [&] {
      for (const auto& [robot, c] : by_robot_) {
        if (!c.confirmed) return false;
      }
      return true;
    });
  }
  //! True when every bridge was heard (any status) before `deadline`: its participant is
  //! discovered, so its readers match us at about the same time.
  bool wait_until_heard(Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    return changed_.wait_until(lock, deadline, [&] {
      for (const auto& [robot, c] : by_robot_) {
        if (!c.last) return false;
      }
      return true;
    });
  }
  //! "bridge-left (no status heard), bridge-right (running, stop not engaged)".
  std::string missing() const {
    std::lock_guard lock(mutex_);
    std::string out;
    for (const auto& [robot, c] : by_robot_) {
      if (c.confirmed) continue;
      std::string said = "no status heard";
      if (c.last) {
        said = c.last->state() + ", stop " + (c.last->stop_engaged() ? "engaged" : "not engaged");
        if (!c.last->reason().empty()) said += ": " + c.last->reason();
      }
      out += (out.empty() ? "" : ", ") + ("bridge-" + robot) + " (" + said + ")";
    }
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  const bool engaged_;
  bool sent_{false};
  std::map<std::string, Confirmation> by_robot_;
};

int stop_command(const StopArgs& args, const app::CommonOptions& common) {
  const std::vector<std::string> robots = args.robot.empty()
                                              ? std::vector<std::string>{"left", "right"}
                                              : std::vector<std::string>{args.robot};
  const bool engage = !args.release;
  const auto started = Clock::now();
  services::Node node("duo_stop", "/duo", app::resolve_domain(common.domain));
  Confirmations confirmations(robots, engage);
  std::vector<std::shared_ptr<services::Subscription<duo_msgs::msg::BridgeStatus>>> statuses;
  for (const auto& robot : robots) {
    statuses.push_back(node.create_subscription<duo_msgs::msg::BridgeStatus>(
        "/duo/" + robot + "/bridge_status", QosProfile::reliable(),
        [&confirmations, robot](const duo_msgs::msg::BridgeStatus& s) {
          confirmations.heard(robot, s);
        }));
  }
  // Transient local: a bridge that matches us late (discovery, or starting now) still gets it;
  // the holders' relays keep it once we are gone.
  auto writer = node.create_publisher<duo_msgs::msg::Stop>("/duo/stop", QosProfile::latched(1));
  duo_msgs::msg::Stop m;
  m.who("operator");
  m.why(!args.why.empty()
            ? args.why
            : std::string("duo stop") + (engage ? "" : " --release") + " from " + host_name());
  m.engage(engage);
  m.robot(args.robot);
  // Discovery of this new participant takes tens to hundreds of milliseconds: wait (a part of
  // the 1 s) for the writer to match as many readers as the addressed bridges have (two each),
  // so that the write goes straight out to them rather than on their discovery of us.
  const auto deadline = started + kConfirmWithin;
  if (confirmations.wait_until_heard(started + kMatchWithin)) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(started + kMatchWithin -
                                                                            Clock::now());
    writer->wait_for_subscribers(2 * robots.size(), std::max(left, std::chrono::milliseconds(0)));
  }
  confirmations.sent();
  m.stamp() = services::now_stamp();
  writer->publish(m);
  const std::string what = engage ? "stop engaged" : "stop released";
  const std::string whom = args.robot.empty() ? "every robot" : "robot " + args.robot;
  if (!confirmations.wait_until(deadline)) {
    std::cerr << app::error_line(what + " for " + whom + ", not confirmed within " +
                                 std::to_string(kConfirmWithin.count()) +
                                 " ms by: " + confirmations.missing())
              << "\n";
    return app::kExitFailed;
  }
  std::cout << what << " for " << whom << ": confirmed by bridge-"
            << (args.robot.empty() ? "left and bridge-right" : args.robot) << "\n";
  return app::kExitOk;
}

}  // namespace

Command add_stop_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<StopArgs>();
  CLI::App* app = duo.add_subcommand(
      "stop",
      "Stop the robots (zero torque, latched until --release) and wait for the bridges to "
      "confirm");
  app->add_option("--robot", args->robot, "Only this robot (left|right); default: every robot")
      ->check(CLI::IsMember({"left", "right"}));
  app->add_option("--why", args->why, "The reason, shown in every status and log")
      ->check(app::not_empty());
  app->add_flag("--release", args->release, "Release the stop instead of engaging it");
  return {app, [args, &common] { return stop_command(*args, common); }};
}

std::string host_name() {
  std::array<char, 256> name{};
  if (::gethostname(name.data(), name.size() - 1) != 0) return "an unnamed host";
  return name.data();
}

int run_stop(const std::string& robot, const std::string& why, bool release,
             const app::CommonOptions& common) {
  return stop_command({robot, why, release}, common);
}

}  // namespace duo::cli
