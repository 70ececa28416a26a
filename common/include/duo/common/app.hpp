#pragma once
// What every TetherDuo program shares: the common options, the exit-code convention of
// ../shared/spec/cli.md, signal handling and systemd notification.

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace duo::app {

//! Exit codes of cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // the work ran but failed
inline constexpr int kExitBadInput = 2;  // bad input or usage

//! Options every program takes.
struct CommonOptions {
  std::optional<int> domain;  // --domain; else DUO_DOMAIN_ID, else ROS_DOMAIN_ID, else 0
  std::string log_level{"info"};
  std::string config;  // --config FILE
};

//! Adds --version, --domain, --log-level and --config to `app` (its --help is CLI11's).
void add_common_options(CLI::App& app, CommonOptions& options);

//! The domain id of cli.md/topics.md. Throws std::invalid_argument on a bad environment value.
int resolve_domain(const std::optional<int>& flag);

//! Parses argv, applies --log-level, then runs `body`, mapping failures onto exit codes:
//! usage errors and std::invalid_argument -> 2 with one line on stderr; other exceptions -> 1.
int run(CLI::App& app, int argc, char** argv, CommonOptions& options,
        const std::function<int()>& body);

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
