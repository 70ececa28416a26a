#include "duo/planner_service/remote_client.hpp"

#include <unistd.h>

#include <atomic>
#include <future>
#include <random>
#include <thread>

#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/planner_service/error_code.hpp"
#include "duo/planner_service/error_plan.hpp"
#include "duo/planner_service/request_codec.hpp"
#include "duo/services/node.hpp"

namespace duo::planner_service {
namespace {

using Request = duo_msgs::srv::PlanTask_Request;
using Response = duo_msgs::srv::PlanTask_Response;

// The message of the error plan for an error reply: what happened, by its code (kept in
// brackets, so a script can still grep it), then the service's own message. A code this
// client does not know (a newer service) is shown as it came and logged, never fatal.
std::string describe_error(const std::string& error_code, const std::string& message) {
  const std::string tag = error_code.empty() ? "" : " [" + error_code + "]";
  const auto code = parse_error_code(error_code);
  if (!code && !error_code.empty()) {
    log::get("duo")->warn("the planning service sent an unknown error_code '{}'", error_code);
  }
  std::string what = "the planning service refused the request";
  if (code == ErrorCode::kPlanningFailed) what = "the planning service could not plan the task";
  if (code == ErrorCode::kInternal) what = "the planning service failed";
  if (code == ErrorCode::kCancelled) what = "the request was cancelled on the planning service";
  return what + tag + ": " + message;
}

}  // namespace

std::string make_request_id() {
  static std::atomic<int> counter{0};
  char host[64] = {0};
  ::gethostname(host, sizeof(host) - 1);
  std::random_device rd;
  return std::string(host) + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
         "-" + std::to_string(rd() % 100000);
}

core::Plan plan_remote(const core::Scenario& scenario, const RemoteOptions& options) {
  auto log = log::get("duo");
  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  const std::string id = make_request_id();

  services::Node node("duo_plan_client_" + std::to_string(::getpid()), "/duo", options.domain_id);
  auto progress = node.create_subscription<duo_msgs::msg::PlanProgress>(
      "/duo/plan/progress", services::QosProfile::reliable(10),
      [&](const duo_msgs::msg::PlanProgress& p) {
        if (p.request_id() != id || !options.on_progress) return;
        options.on_progress(
            {p.stage(), static_cast<int>(p.iteration()), p.cost(), p.elapsed(), p.message()});
      });
  auto cancel = node.create_publisher<duo_msgs::msg::PlanCancel>(
      "/duo/plan/cancel", services::QosProfile::reliable(10));
  auto client = node.create_client<Request, Response>("/duo/plan");

  // In slices, so that a cancel (Ctrl-C) ends the wait at once rather than at the timeout.
  bool found = false;
  while (!(found = client->wait_for_service(std::chrono::milliseconds(50))) &&
         std::chrono::steady_clock::now() < deadline) {
    if (options.should_cancel && options.should_cancel()) {
      return error_plan(scenario, "cancelled while waiting for the planning service");
    }
  }
  if (!found) {
    throw NoService("no planning service answered on /duo/plan on DDS domain " +
                    std::to_string(options.domain_id) + " within " +
                    input::number(std::chrono::duration<double>(options.timeout).count()) +
                    " s (is duo-planner running on that domain?)");
  }
  // The progress subscription should see the service's writer before the work starts, so
  // that the first reports are not missed; it is not worth failing the request over.
  progress->wait_for_publishers(1, std::chrono::milliseconds(500));

  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  const Request request = encode_request(scenario, id, std::chrono::duration<double>(left).count());
  auto call = std::async(std::launch::async, [&] {
    return client->call(request, std::max(left, std::chrono::milliseconds(1)));
  });
  bool cancelled = false;
  while (call.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
    if (!cancelled && options.should_cancel && options.should_cancel()) {
      cancelled = true;
      log->warn("cancelling request {} on the service", id);
      duo_msgs::msg::PlanCancel c;
      c.request_id(id);
      cancel->publish(c);
    }
  }
  const auto result = call.get();
  if (!result.ok()) return error_plan(scenario, result.message);
  const auto& reply = *result.reply;
  const auto status = core::parse_plan_status(reply.status());
  if (!status) {
    return error_plan(scenario, "the planning service sent an unknown status '" + reply.status() +
                                    "': " + reply.message());
  }
  if (*status == core::PlanStatus::kError || reply.plan_json().empty()) {
    return error_plan(scenario, describe_error(reply.error_code(), reply.message()));
  }
  try {
    return core::plan_from_json(reply.plan_json(), "the reply to request " + id);
  } catch (const core::PlanFileError& e) {
    return error_plan(scenario, std::string("the planning service sent a bad plan: ") + e.what());
  }
}

}  // namespace duo::planner_service
