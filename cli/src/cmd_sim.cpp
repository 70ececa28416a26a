// duo sim reset [--timeout S]: the simulator's /duo/sim/reset (docs/simulator.md, "Reset"):
// the robots, the net and the objects back at the scenario's start, the stack running on.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {
namespace {

constexpr const char* kService = "/duo/sim/reset";

struct SimArgs {
  double timeout{5.0};  // [s] discovery and the reply, in all
};

//! "duo sim reset (user@host, pid N)": who asked, for the simulator's log and trace.
std::string who() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const char* user = std::getenv("USER");
  return std::string("duo sim reset (") + (user ? user : "?") + "@" + host + ", pid " +
         std::to_string(::getpid()) + ")";
}

int reset(const SimArgs& args, const app::CommonOptions& common) {
  using Request = duo_msgs::srv::SimReset_Request;
  using Response = duo_msgs::srv::SimReset_Response;
  services::Node node("duo_sim_reset", "/duo", app::resolve_domain(common.domain));
  auto client = node.create_client<Request, Response>(kService);
  Request request;
  request.who(who());
  const auto timeout = std::chrono::milliseconds(static_cast<long>(args.timeout * 1000));
  const auto result = client->call(request, timeout);
  if (!result.ok()) {
    // No simulator (or none that answered): the stack is not what the user thinks it is.
    std::cerr << app::error_line("duo sim reset: " + result.message + " (is duo-sim running on " +
                                 "domain " + std::to_string(node.domain_id()) + "?)")
              << "\n";
    return app::kExitBadInput;
  }
  const std::string message = input::printable(result.reply->message(), 400);
  if (!result.reply->ok()) {
    std::cout << "refused: " << message << "\n";
    return app::kExitFailed;
  }
  std::cout << "done: " << message << "\n";
  return app::kExitOk;
}

}  // namespace

Command add_sim_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* app = duo.add_subcommand("sim", "The simulator's services");
  app->require_subcommand(1);
  CLI::App* reset_app = app->add_subcommand(
      "reset",
      "Put the robots, the net and the objects back at the scenario's start (duo-sim's "
      "/duo/sim/reset); refused while a wheel is driven");
  reset_app
      ->add_option("--timeout", args->timeout,
                   "Seconds to wait for the simulator's answer (default 5)")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  return {app, [args, reset_app, &common]() -> int {
            if (reset_app->parsed()) return reset(*args, common);
            return app::kExitBadInput;
          }};
}

}  // namespace duo::cli
