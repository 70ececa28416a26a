// duo-planner: the planning service. Serves /duo/plan (PlanTask) with a pool of workers,
// publishes each request's progress on /duo/plan/progress and takes cancels on
// /duo/plan/cancel. Every request is validated here too: a bad one gets an error reply and
// the service keeps serving.
#include <chrono>
#include <mutex>
#include <optional>

#include "duo/core/plan.hpp"
#include "duo/planner_service/error_code.hpp"
#include "duo/planner_service/request_codec.hpp"
#include "duo/planner_service/service_config.hpp"
#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"

namespace {

using duo::planner_service::ErrorCode;
using duo::planner_service::JobEnd;
using duo::planner_service::PlanningPool;
using Request = duo_msgs::srv::PlanTask_Request;
using Response = duo_msgs::srv::PlanTask_Response;
using Server = duo::services::ServiceServer<Request, Response>;
using Clock = std::chrono::steady_clock;

// `code` only for an error plan: ok and infeasible replies carry an empty error_code.
Response reply_of(const std::string& id, const duo::core::Plan& plan,
                  std::optional<ErrorCode> code) {
  Response r;
  r.request_id(id);
  r.status(duo::core::to_string(plan.status));
  r.message(plan.message);
  r.error_code(code ? to_string(*code) : "");
  if (plan.status != duo::core::PlanStatus::kError) r.plan_json(duo::core::plan_to_json(plan));
  return r;
}

Response error_reply(const std::string& id, ErrorCode code, const std::string& msg) {
  Response r;
  r.request_id(id);
  r.status(duo::core::to_string(duo::core::PlanStatus::kError));
  r.error_code(to_string(code));
  r.message(msg);
  return r;
}

int serve(const CLI::App& app, const duo::app::CommonOptions& common) {
  auto log = duo::log::get("planner_service");
  const auto config = duo::planner_service::load_service_config(common.config);
  if (duo::app::print_config(app, common, duo::config::to_yaml(config))) return duo::app::kExitOk;
  duo::app::install_signal_handlers();

  duo::services::Node node("planner", "/duo", duo::app::resolve_domain(common.domain));
  auto progress = node.create_publisher<duo_msgs::msg::PlanProgress>(
      "/duo/plan/progress", duo::services::QosProfile::reliable(10));

  duo::planner::PlanLimits limits;
  limits.max_planning_time_s = config.limits.max_planning_time_s;
  limits.max_N = config.limits.max_N;
  PlanningPool pool(config.pool, limits);

  // The server replies from worker threads; it is created after the pool and reset first.
  std::shared_ptr<Server> server;
  std::mutex server_mutex;
  auto send = [&](const duo::services::RequestHandle& h, const Response& r) {
    std::shared_ptr<Server> s;
    {
      std::lock_guard lock(server_mutex);
      s = server;
    }
    if (s) s->reply(h, r);
  };

  const auto min_gap = std::chrono::duration<double>(1.0 / config.progress_rate_hz);
  // Held while the server is created: a request that arrives meanwhile waits for `server`.
  std::unique_lock creating(server_mutex);
  server = node.create_service<Request, Response>(
      "/duo/plan", [&](const duo::services::RequestHandle& h, const Request& req) {
        const std::string id = req.request_id();
        if (id.empty()) {
          send(h, error_reply(id, ErrorCode::kBadRequest, "request_id: must not be empty"));
          return;
        }
        duo::core::Scenario scenario;
        try {
          scenario = duo::planner_service::decode_request(req, config.limits);
        } catch (const duo::planner_service::BadRequest& e) {
          log->warn("request {} refused: {}", id, e.what());
          send(h, error_reply(id, ErrorCode::kBadRequest, e.what()));
          return;
        }
        const auto accepted = Clock::now();
        auto last_progress = std::make_shared<Clock::time_point>();
        duo::planner_service::JobCallbacks callbacks;
        callbacks.on_progress = [&, id, accepted, last_progress](const duo::planner::Progress& p) {
          const auto now = Clock::now();
          if (now - *last_progress < min_gap) return;
          *last_progress = now;
          duo_msgs::msg::PlanProgress m;
          m.request_id(id);
          m.stage(duo::planner::to_string(p.stage));
          m.iteration(static_cast<uint32_t>(std::max(0, p.iteration)));
          m.cost(p.cost);
          m.elapsed(std::chrono::duration<double>(now - accepted).count());
          progress->publish(m);
        };
        callbacks.on_done = [&, h, id](const duo::core::Plan& plan, JobEnd end) {
          // An error plan the planner returned (a leg with no path, its time limit) is about
          // the task: planning_failed, not worth retrying as is. A planner that threw is a
          // fault of the service: internal, worth reporting. A client tells them apart.
          std::optional<ErrorCode> code;
          switch (end) {
            case JobEnd::kCancelled: code = ErrorCode::kCancelled; break;
            case JobEnd::kShuttingDown: code = ErrorCode::kShuttingDown; break;
            case JobEnd::kFailed: code = ErrorCode::kInternal; break;
            case JobEnd::kPlanned:
              if (plan.status == duo::core::PlanStatus::kError) code = ErrorCode::kPlanningFailed;
              break;
          }
          Response r = reply_of(id, plan, code);
          if (end == JobEnd::kShuttingDown) r.message("shutting down");
          send(h, r);
        };
        const auto submitted = pool.submit(id, std::move(scenario), req.max_time(), callbacks);
        switch (submitted) {
          case PlanningPool::Submit::kAccepted: {
            log->info("request {} ({}) accepted", id, req.name());
            duo_msgs::msg::PlanProgress m;
            m.request_id(id);
            m.stage("queued");
            progress->publish(m);
            break;
          }
          case PlanningPool::Submit::kBusy:
            log->warn("request {} refused: busy", id);
            send(h, error_reply(id, ErrorCode::kBusy,
                                "busy: every worker is planning and the queue is full; try "
                                "again later"));
            break;
          case PlanningPool::Submit::kShuttingDown:
            send(h, error_reply(id, ErrorCode::kShuttingDown, "shutting down"));
            break;
          case PlanningPool::Submit::kDuplicateId:
            send(h, error_reply(id, ErrorCode::kBadRequest, "request_id: already being planned"));
            break;
        }
      });
  creating.unlock();
  auto cancels = node.create_subscription<duo_msgs::msg::PlanCancel>(
      "/duo/plan/cancel", duo::services::QosProfile::reliable(10),
      [&](const duo_msgs::msg::PlanCancel& c) {
        if (pool.cancel(c.request_id())) log->info("request {} cancelled", c.request_id());
      });

  log->info("serving /duo/plan on domain {} with {} worker(s), queue {}", node.domain_id(),
            pool.workers(), config.pool.queue_limit);
  duo::app::notify_ready();
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
    duo::app::notify_watchdog();
  }
  duo::app::notify_stopping();
  log->info("shutting down: cancelling {} running and {} queued request(s)", pool.running(),
            pool.queued());
  pool.shutdown();  // every pending request gets "error: shutting down"
  {
    std::lock_guard lock(server_mutex);
    server->flush(std::chrono::seconds(2));  // those replies reach their clients before we go
    server.reset();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TetherDuo planning service: plans PlanTask requests on /duo/plan", "duo-planner"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  return duo::app::run(app, argc, argv, common, [&] { return serve(app, common); });
}
