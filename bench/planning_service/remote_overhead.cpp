// bench-remote-plan: what planning on the service costs over planning in the process, for one
// scenario: the request's size on the wire, the time to the first progress report, and the
// total time, each for a local and a remote plan of the same scenario.
//
//   build/bin/bench-remote-plan [SCENARIO] [--runs 3] [--domain N]
//
// The service (build/bin/duo-planner) is started by the bench as a child process.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "duo/common/app.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner_service/remote_client.hpp"
#include "duo/planner_service/request_codec.hpp"
#include "duo_msgs/srv/PlanTaskPubSubTypes.h"

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Overhead of a remote plan over a local one", "bench-remote-plan"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::string scenario_file = std::string(DUO_SOURCE_DIR) + "/scenarios/lab-8.yaml";
  int runs = 3;
  app.add_option("SCENARIO", scenario_file, "scenario (default scenarios/lab-8.yaml)");
  app.add_option("--runs", runs, "plans of each kind")->check(CLI::PositiveNumber);
  return duo::app::run(app, argc, argv, common, [&] {
    const int domain = duo::app::resolve_domain(common.domain);
    const auto scenario = duo::core::load_scenario(scenario_file);

    const auto request = duo::planner_service::encode_request(scenario, "size-probe");
    duo_msgs::srv::PlanTask_RequestPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(
        type.getSerializedSizeProvider(const_cast<duo_msgs::srv::PlanTask_Request*>(&request))());
    type.serialize(const_cast<duo_msgs::srv::PlanTask_Request*>(&request), &payload);

    const pid_t service = ::fork();
    if (service == 0) {
      const std::string d = std::to_string(domain);
      const std::string exe = std::string(DUO_BIN_DIR) + "/duo-planner";
      ::execl(exe.c_str(), exe.c_str(), "--domain", d.c_str(), "--log-level", "warn",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }

    std::vector<double> local_first, local_total, remote_first, remote_total;
    std::size_t reply_bytes = 0;
    for (int i = 0; i < runs; ++i) {
      const auto t0 = Clock::now();
      double first = -1;
      duo::planner::PlanRequestOptions o;
      o.on_progress = [&](const duo::planner::Progress&) {
        if (first < 0) first = seconds_since(t0);
      };
      const auto plan = duo::planner::plan(scenario, o);
      local_total.push_back(seconds_since(t0));
      local_first.push_back(first);
      reply_bytes = duo::core::plan_to_json(plan).size();
    }
    for (int i = 0; i < runs; ++i) {
      const auto t0 = Clock::now();
      double first = -1;
      duo::planner_service::RemoteOptions o;
      o.domain_id = domain;
      o.timeout = std::chrono::seconds(300);
      o.on_progress = [&](const duo::planner_service::RemoteProgress&) {
        if (first < 0) first = seconds_since(t0);
      };
      const auto plan = duo::planner_service::plan_remote(scenario, o);
      remote_total.push_back(seconds_since(t0));
      remote_first.push_back(first);
      if (plan.status == duo::core::PlanStatus::kError) {
        std::fprintf(stderr, "remote plan failed: %s\n", plan.message.c_str());
      }
    }
    ::kill(service, SIGTERM);
    ::waitpid(service, nullptr, 0);

    std::printf(
        "%s: request %u bytes on the wire (grid %dx%d), plan JSON %zu bytes; "
        "median of %d runs\n",
        scenario.name.c_str(), payload.length, scenario.grid.width(), scenario.grid.height(),
        reply_bytes, runs);
    std::printf("%-8s %18s %12s\n", "", "first progress [s]", "total [s]");
    std::printf("%-8s %18.3f %12.3f\n", "local", median(local_first), median(local_total));
    std::printf("%-8s %18.3f %12.3f\n", "remote", median(remote_first), median(remote_total));
    std::printf("%-8s %18.3f %12.3f\n", "overhead", median(remote_first) - median(local_first),
                median(remote_total) - median(local_total));
    return 0;
  });
}
