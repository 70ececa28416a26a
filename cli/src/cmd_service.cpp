// duo service list | call /duo/plan SCENARIO: the services on the domain, and a call of the
// planning service (a thin alias of `duo plan SCENARIO --remote`).
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "command.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"

namespace duo::cli {
namespace {

struct ServiceArgs {
  double wait{2.0};  // list: seconds of discovery
  std::string service;
  std::string scenario;
  std::string out;
  std::string plot;
  double timeout{60.0};
};

// A service is visible as a request reader ("rq/<name>Request") on some participant.
int list_services(const ServiceArgs& args, const app::CommonOptions& common) {
  services::Node node("duo_service_list", "/duo", app::resolve_domain(common.domain));
  // Discovery takes a moment: collect what arrives within the window, then report it.
  app::install_signal_handlers();
  app::wait_for_shutdown(std::chrono::milliseconds(static_cast<long>(args.wait * 1000)));
  std::map<std::string, std::pair<std::string, std::set<std::string>>> found;
  for (const auto& e : node.graph().endpoints) {
    const std::string prefix = "rq";
    const std::string suffix = "Request";
    if (e.writer || e.topic.rfind(prefix, 0) != 0 ||
        e.topic.size() <= prefix.size() + suffix.size() ||
        e.topic.compare(e.topic.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string name = e.topic.substr(2, e.topic.size() - 2 - suffix.size());
    std::string type = e.type;  // duo_msgs::srv::dds_::PlanTask_Request_ -> duo_msgs/srv/PlanTask
    if (auto p = type.find("::dds_::"); p != std::string::npos) type.replace(p, 8, "/");
    if (auto p = type.find("::"); p != std::string::npos) type.replace(p, 2, "/");
    if (auto p = type.rfind("_Request_"); p != std::string::npos) type.erase(p);
    found[name].first = type;
    found[name].second.insert(e.participant);
  }
  if (found.empty()) {
    std::cerr << "no services found on domain " << node.domain_id() << " within " << args.wait
              << " s\n";
    return app::kExitFailed;
  }
  for (const auto& [name, info] : found) {
    std::string servers;
    for (const auto& s : info.second) servers += (servers.empty() ? "" : ", ") + s;
    std::cout << fmt::format("{}  [{}]  served by {}\n", name, info.first, servers);
  }
  return app::kExitOk;
}

}  // namespace

Command add_service_command(CLI::App& duo, const app::CommonOptions& common) {
  auto args = std::make_shared<ServiceArgs>();
  CLI::App* app = duo.add_subcommand("service", "Services on the DDS domain");
  app->require_subcommand(1);
  CLI::App* list = app->add_subcommand("list", "List the services that answer on the domain");
  add_discovery_wait_option(*list, args->wait);
  CLI::App* call = app->add_subcommand("call",
                                       "Call a service: call /duo/plan SCENARIO plans "
                                       "remotely (as duo plan --remote)");
  call->add_option("SERVICE", args->service, "The service name")->required();
  call->add_option("SCENARIO", args->scenario, "The scenario file (YAML)")->required();
  call->add_option("--out", args->out, "Write the plan (JSON of plan.md) to this file")
      ->check(app::output_file());
  call->add_option("--plot", args->plot, "Draw the plan to this .svg or .png file")
      ->check(app::output_file());
  call->add_option("--timeout", args->timeout, "Seconds to wait for the reply")
      ->check(app::number_in(config::Rule::above_up_to(0, kMaxTimeout), "s"));
  return {
      app, [args, list, call, &common]() -> int {
        if (list->parsed()) return list_services(*args, common);
        if (call->parsed()) {
          if (args->service != "/duo/plan") {
            std::cerr << app::error_line("duo service call: only /duo/plan can be called, got '" +
                                         input::printable(args->service, 40) + "'")
                      << "\n";
            return app::kExitBadInput;
          }
          return run_remote_plan(args->scenario, args->out, args->plot, args->timeout,
                                 common.domain);
        }
        return app::kExitBadInput;
      }};
}

}  // namespace duo::cli
