#pragma once
// What every TetherDuo program shares: the common options, the exit-code convention of
// ../shared/spec/cli.md, signal handling and systemd notification.

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "duo/common/config/rule.hpp"
#include "duo/common/dds_profile.hpp"
#include "duo/common/dds_security.hpp"

namespace duo::app {

//! Exit codes of cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    // the work ran but failed
inline constexpr int kExitBadInput = 2;  // bad input or usage

//! Options every program takes.
struct CommonOptions {
  std::optional<int> domain;  // --domain; else DUO_DOMAIN_ID, ROS_DOMAIN_ID, the machine's, 0
  std::optional<std::string> dds_profile;  // --dds-profile FILE (dds_profile.hpp)
  std::optional<std::string> security;     // --security KEYSTORE|off (dds_security.hpp)
  std::string identity;                    // --identity NAME; "" = the program's role
  std::string log_level{"info"};
  std::string config;        // --config FILE
  bool print_config{false};  // --print-config: print the effective configuration, exit 0
};

//! Adds --version, --domain, --dds-profile, --security, --identity, --log-level, --config and
//! --print-config to `app`
//! (its --help is CLI11's).
void add_common_options(CLI::App& app, CommonOptions& options);

//! Adds --robot-description FILE (the robot of docs/robot.md; without it, the shipped
//! TurtleBot3 Waffle Pi) to a program that needs the robot's dimensions.
void add_robot_description_option(CLI::App& app, std::string& file);

//! The checks of a path option, worded as duo::input words them (one line, exit 2):
//! a file the program reads ("no such file", "is a directory, not a file", ...) ...
CLI::Validator readable_file();
//! ... and a file the program writes (its directory must exist; not a directory itself).
CLI::Validator output_file();
//! A numeric option's range, stated once as a config Rule: refuses NaN, infinities and what
//! the rule refuses ("must be in (0, 86400] s, got 1e+308").
CLI::Validator number_in(const config::Rule& rule, const std::string& unit = "");
//! A text option that must not be empty (`--port ''`).
CLI::Validator not_empty();

//! The domain id of cli.md/topics.md: `flag`, else $DUO_DOMAIN_ID, else $ROS_DOMAIN_ID, else
//! the machine's DUO_DOMAIN_ID (machine_environment.hpp), else 0. Throws std::invalid_argument
//! naming the variable (and file) on a bad value.
int resolve_domain(const std::optional<int>& flag);

//! Parses argv, applies --log-level, the DDS profile (resolve_dds_profile, then
//! set_dds_profile) and the security setting (resolve_dds_security, set_dds_security), then runs
//! `body`, mapping failures onto exit codes: usage errors and std::invalid_argument -> 2 with one
//! line on stderr; other exceptions -> 1.
int run(CLI::App& app, int argc, char** argv, CommonOptions& options,
        const std::function<int()>& body);

//! With --print-config, writes the effective configuration (`yaml`, from config::to_yaml of
//! each of the program's config structs) to stdout under a header naming the program, its
//! domain, DDS profile and log level, and returns true: the program then exits 0 without starting
//! anything.
bool print_config(const CLI::App& app, const CommonOptions& options, const std::string& yaml);

//! The one line a refusal prints: "error: <what>", prefixed once whatever `what` holds, with
//! control characters and non-UTF-8 bytes escaped and at most a few hundred characters.
std::string error_line(const std::string& what);

//! Installs SIGINT/SIGTERM handlers that set a flag (and wake wait_for_shutdown). Idempotent.
//! Until it is called a signal ends the program at once (the default action), so a program
//! calls it where it starts polling shutdown_requested(), not before a long set-up. A second
//! signal after the flag is set ends the program at once too: nothing can make it deaf.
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
