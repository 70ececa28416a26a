// duo security create-keystore DIR | create-identity DIR NAME [--role R] [--expires DATE]
// [--force] | check DIR NAME: the DDS Security keystore (docs/security.md), made and checked
// with duo_security (DDS-free). Run where the CA keys may live: the operator's laptop.
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/roles.hpp"

namespace duo::cli {
namespace {

namespace sec = duo::security;

struct SecurityArgs {
  std::string dir;
  std::string name;
  std::string role;
  std::string expires;
  bool force{false};
};

//! Runs `body`, mapping the library's refusals onto cli.md's exit codes: bad input 2, a
//! failure while writing 1.
template <typename Body>
int guarded(const std::string& what, Body&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    std::cerr << app::error_line("duo security " + what + ": " + e.what()) << "\n";
    return app::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << app::error_line("duo security " + what + ": " + e.what()) << "\n";
    return app::kExitFailed;
  }
}

int create_keystore(const SecurityArgs& a) {
  return guarded("create-keystore", [&] {
    sec::create_keystore(a.dir);
    const auto dir = input::printable_path(a.dir);
    std::cout << "keystore " << dir << ": identity CA and permissions CA (keys in " << dir
              << "/private, keep them on this machine only), governance, CRL\n";
    for (const auto& id : sec::standard_identities()) {
      std::cout << "identity " << id << ": " << dir << "/enclaves/" << id << "\n";
    }
    std::cout << "next: copy each machine's enclaves/<identity> directories to it (a robot: its "
                 "bridge, controller and localiser; never private/), then check one with "
                 "`duo security check "
              << dir << " NAME`\n";
    return app::kExitOk;
  });
}

int create_identity(const SecurityArgs& a) {
  return guarded("create-identity", [&] {
    sec::IdentityOptions options;
    options.role = a.role;
    options.replace = a.force;
    if (!a.expires.empty()) {
      options.not_after = sec::parse_utc_time(a.expires);
      if (!options.not_after) {
        throw std::invalid_argument(
            "--expires takes YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ (UTC), got '" +
            input::printable(a.expires) + "'");
      }
      if (*options.not_after <= std::chrono::system_clock::now()) {
        log::get("duo")->warn("identity {} expires {}, in the past: every program will refuse it",
                              a.name, sec::format_utc_time(*options.not_after));
      }
    }
    sec::create_identity(a.dir, a.name, options);
    const auto files = sec::enclave_files(a.dir, a.name);
    std::cout << "identity " << a.name << " (role " << (a.role.empty() ? a.name : a.role)
              << "): " << input::printable_path(files.dir) << "\n";
    if (a.force) {
      std::cout << "the old certificate is revoked in " << input::printable_path(a.dir)
                << "/public/identity_ca.crl.pem: copy identity_ca.crl.pem (every enclave has it) "
                   "to every machine\n";
    }
    return app::kExitOk;
  });
}

int check(const SecurityArgs& a) {
  return guarded("check", [&] {
    if (const auto problem = sec::identity_problem(a.name); !problem.empty()) {
      throw std::invalid_argument(problem + ", got '" + input::printable(a.name) + "'");
    }
    const auto s = sec::check_identity_summary(sec::enclave_files(a.dir, a.name), a.name);
    std::cout << "ok: " << a.name << " (" << s.subject << "), valid until "
              << sec::format_utc_time(s.not_after) << ", may publish " << s.publish.size()
              << " topics, subscribe " << s.subscribe.size() << "\n";
    return app::kExitOk;
  });
}

}  // namespace

Command add_security_command(CLI::App& duo, const app::CommonOptions& /*common*/) {
  auto args = std::make_shared<SecurityArgs>();
  CLI::App* app = duo.add_subcommand("security", "The DDS Security keystore: CAs and identities");
  app->require_subcommand(1);

  CLI::App* keystore = app->add_subcommand(
      "create-keystore", "Make a keystore: two CAs, the governance and every standard identity");
  keystore->add_option("DIR", args->dir, "A new (or empty) directory")->required();

  CLI::App* identity = app->add_subcommand(
      "create-identity", "Issue an identity (key, certificate, signed permissions)");
  identity->add_option("DIR", args->dir, "The keystore")->required();
  identity->add_option("NAME", args->name, "The identity (its certificate's CN)")->required();
  identity->add_option("--role", args->role,
                       "Whose permissions it gets (a standard identity; default: NAME's own)");
  identity->add_option("--expires", args->expires,
                       "Expiry, YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ (UTC; default in 10 years)");
  identity->add_flag("--force", args->force,
                     "Replace an existing identity, revoking its certificate (rotation)");

  CLI::App* check_app =
      app->add_subcommand("check", "Check an identity as every program does before it starts");
  check_app->add_option("DIR", args->dir, "The keystore")->required();
  check_app->add_option("NAME", args->name, "The identity")->required();

  return {app, [args, keystore, identity, check_app]() -> int {
            if (keystore->parsed()) return create_keystore(*args);
            if (identity->parsed()) return create_identity(*args);
            if (check_app->parsed()) return check(*args);
            return app::kExitBadInput;
          }};
}

}  // namespace duo::cli
