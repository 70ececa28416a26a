#include "duo/common/app.hpp"

#include <systemd/sd-daemon.h>

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <stdexcept>

#include "duo/common/config/error.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/common/machine_environment.hpp"

#ifndef DUO_VERSION
#define DUO_VERSION "0.0.0"
#endif

namespace duo::app {
namespace {

constexpr std::size_t kMaxErrorLine = 400;  // characters of one refusal

std::atomic<bool> g_shutdown{false};
std::atomic<int> g_signals{0};
std::mutex g_mutex;
std::condition_variable g_cv;
// Only atomics, signal() and raise() are async-signal-safe here; waiters poll the flag
// (wait_for_shutdown). A second signal takes the default action: the program ends at once
// even when whatever should poll the flag does not.
extern "C" void on_signal(int sig) {
  g_shutdown.store(true);
  if (g_signals.fetch_add(1) >= 1) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

// `name`: the variable, or "<file>: <variable>" for the machine's file.
int parse_domain(const std::string& name, const std::string& text) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used != text.size() || v < 0 || v > 232) throw std::out_of_range("");
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument(name + "='" + input::printable(text, 40) +
                                "' is not a DDS domain id (0-232)");
  }
}

}  // namespace

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.set_version_flag("--version", std::string("tetherduo ") + DUO_VERSION);
  app.add_option("--domain", options.domain,
                 "DDS domain id (else DUO_DOMAIN_ID, ROS_DOMAIN_ID, /etc/duo/environment's, 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", options.dds_profile,
                 "Fast DDS XML profile (else DUO_DDS_PROFILE, /etc/duo/environment's, none)")
      ->check(readable_file());
  app.add_option("--security", options.security,
                 "DDS Security keystore, or 'off' (else DUO_SECURITY, /etc/duo/environment's, "
                 "off; docs/security.md)");
  app.add_option("--identity", options.identity,
                 "the keystore's identity to use (default: the program's role, e.g. bridge-left)")
      ->check(not_empty());
  app.add_option("--log-level", options.log_level, "trace|debug|info|warn|error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--config", options.config, "YAML config file")->check(readable_file());
  app.add_flag("--print-config", options.print_config,
               "Print the effective configuration (defaults, then --config, then flags) and exit");
}

void add_robot_description_option(CLI::App& app, std::string& file) {
  app.add_option("--robot-description", file,
                 "Robot description YAML (default: the built-in TurtleBot3 Waffle Pi)")
      ->check(readable_file());
}

CLI::Validator readable_file() {
  return CLI::Validator(
      [](const std::string& path) { return input::path_message(path, input::file_problem(path)); },
      "FILE");
}

CLI::Validator output_file() {
  return CLI::Validator(
      [](const std::string& path) {
        return input::path_message(path, input::output_problem(path));
      },
      "FILE");
}

CLI::Validator number_in(const config::Rule& rule, const std::string& unit) {
  return CLI::Validator(
      [rule, unit](const std::string& text) -> std::string {
        // strtod reads what CLI11 would convert (nan, inf and 1e308 included).
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) {
          return "expected a number, got '" + input::printable(text, 40) + "'";
        }
        if (!std::isfinite(v)) return "must be a finite number, got " + input::number(v);
        const std::string why = rule.check(v, unit);
        return why.empty() ? ""
                           : "must be " + rule.summary() + (unit.empty() ? "" : " " + unit) +
                                 ", got " + input::number(v);
      },
      rule.summary());
}

CLI::Validator not_empty() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        return text.empty() ? "must not be empty" : "";
      },
      "TEXT");
}

bool print_config(const CLI::App& app, const CommonOptions& options, const std::string& yaml) {
  if (!options.print_config) return false;
  std::cout << "# " << app.get_name() << ": effective configuration (domain "
            << resolve_domain(options.domain) << ", dds profile " << describe(dds_profile())
            << ", security " << describe_security(dds_security()) << ", log level "
            << options.log_level << (options.config.empty() ? "" : ", from " + options.config)
            << ")\n"
            << yaml << std::flush;
  return true;
}

std::string error_line(const std::string& what) {
  const std::string safe = input::printable(config::one_line(what), kMaxErrorLine);
  return safe.rfind("error: ", 0) == 0 ? safe : "error: " + safe;
}

int resolve_domain(const std::optional<int>& flag) {
  if (flag) return *flag;
  for (const char* name : {"DUO_DOMAIN_ID", "ROS_DOMAIN_ID"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && *v != '\0') return parse_domain(name, v);
  }
  if (const auto v = machine_setting("DUO_DOMAIN_ID"); v && !v->empty()) {
    return parse_domain(machine_environment_path() + ": DUO_DOMAIN_ID", *v);
  }
  return 0;
}

int run(CLI::App& app, int argc, char** argv, CommonOptions& options,
        const std::function<int()>& body) {
  // Until the program installs its handlers a signal ends it (the default action), even when
  // the parent left SIGINT ignored (a shell's background job): every phase answers it.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << error_line(app.get_name() + ": " + e.what()) << "\n";
    return kExitBadInput;
  }
  try {
    log::set_level(options.log_level);
    set_dds_profile(resolve_dds_profile(options.dds_profile));
    set_dds_security(resolve_dds_security(options.security, options.identity));
    return body();
  } catch (const config::ConfigError& e) {
    std::cerr << error_line(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << error_line(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    log::get(app.get_name())->error("{}", e.what());
    return kExitFailed;
  }
}

void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
  });
}

bool shutdown_requested() { return g_shutdown.load(); }

void request_shutdown() {
  g_shutdown.store(true);
  std::lock_guard lock(g_mutex);
  g_cv.notify_all();
}

bool wait_for_shutdown(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(g_mutex);
  // Signals cannot touch the condition variable, so poll the flag in short slices as well.
  while (!g_shutdown.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    g_cv.wait_for(lock, std::min<std::chrono::steady_clock::duration>(
                            deadline - now, std::chrono::milliseconds(20)));
  }
  return true;
}

void notify_ready() { sd_notify(0, "READY=1"); }
void notify_stopping() { sd_notify(0, "STOPPING=1"); }
void notify_status(const std::string& status) { sd_notify(0, ("STATUS=" + status).c_str()); }
void notify_watchdog() {
  if (watchdog_interval()) sd_notify(0, "WATCHDOG=1");
}

std::optional<std::chrono::microseconds> watchdog_interval() {
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) return std::chrono::microseconds(usec);
  return std::nullopt;
}

}  // namespace duo::app
