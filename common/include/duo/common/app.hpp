#pragma once
// What every TetherDuo program shares: the common options, the exit-code convention of
// ../shared/spec/cli.md, signal handling and systemd notification.

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace duo::app {

//! Exit codes of cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // the work ran but failed
inline constexpr int kExitBadInput = 2;  // bad input or usage

//! Options every program takes.
struct CommonOptions {
  std::optional<int> domain;  // --domain; else DUO_DOMAIN_ID, else ROS_DOMAIN_ID, else 0
  std::string log_level{"info"};
  std::string config;        // --config FILE
  bool print_config{false};  // --print-config: print the effective configuration, exit 0
};

//! Adds --version, --domain, --log-level, --config and --print-config to `app` (its --help is
//! CLI11's).
void add_common_options(CLI::App& app, CommonOptions& options);

//! Adds --robot-description FILE (the robot of docs/robot.md; without it, the shipped
//! TurtleBot3 Waffle Pi) to a program that needs the robot's dimensions.
void add_robot_description_option(CLI::App& app, std::string& file);

//! The domain id of cli.md/topics.md. Throws std::invalid_argument on a bad environment value.
int resolve_domain(const std::optional<int>& flag);

//! Parses argv, applies --log-level, then runs `body`, mapping failures onto exit codes:
//! usage errors and std::invalid_argument -> 2 with one line on stderr; other exceptions -> 1.
int run(CLI::App& app, int argc, char** argv, CommonOptions& options,
        const std::function<int()>& body);

//! With --print-config, writes the effective configuration (`yaml`, from config::to_yaml of
//! each of the program's config structs) to stdout under a header naming the program, its domain
//! and log level, and returns true: the program then exits 0 without starting anything.
bool print_config(const CLI::App& app, const CommonOptions& options, const std::string& yaml);

//! The one line a refusal prints: "error: <what>", prefixed once whatever `what` holds.
std::string error_line(const std::string& what);

//! Installs SIGINT/SIGTERM handlers that set a flag (and wake wait_for_shutdown). Idempotent.
void install_signal_handlers();
bool shutdown_requested();
//! Asks for shutdown from inside the process (as a signal would).
void request_shutdown();
//! Blocks until a shutdown is requested or the timeout passes; true when requested.
bool wait_for_shutdown(std::chrono::milliseconds timeout);

//! systemd notification (sd_notify); each is a no-op outside systemd.
void notify_ready();
void notify_stopping();
void notify_status(const std::string& status);
//! WATCHDOG=1, when the unit has WatchdogSec set (else a no-op).
void notify_watchdog();
//! The watchdog interval systemd asked for, if any (half of it is the advised kick period).
std::optional<std::chrono::microseconds> watchdog_interval();

}  // namespace duo::app
