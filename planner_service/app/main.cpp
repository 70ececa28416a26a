// duo-planner: the planning service. Serves /duo/plan (PlanTask) with a pool of workers,
// publishes each request's progress on /duo/plan/progress and takes cancels on
// /duo/plan/cancel. Every request is validated here too: a bad one gets an error reply and
// the service keeps serving.
#include <chrono>
#include <mutex>
#include <optional>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/core/plan_json.hpp"
#include "duo/planner_service/error_code.hpp"
#include "duo/planner_service/request_codec.hpp"
#include "duo/planner_service/service_config.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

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

// The service on its node: takes each request, hands it to the pool, and replies from the
// pool's worker threads when it is done (or at once when it is refused).
class PlanningEndpoint {
 public:
  PlanningEndpoint(duo::services::Node& node, const duo::planner_service::ServiceConfig& config)
      : config_(config),
        progress_(node.create_publisher<duo_msgs::msg::PlanProgress>(
            "/duo/plan/progress", duo::services::QosProfile::reliable(10))),
        status_(node.create_publisher<duo_msgs::msg::PlannerStatus>(
            "/duo/planner/status", duo::services::QosProfile::reliable(1))),
        min_gap_(1.0 / config.progress_rate_hz),
        pool_(config.pool, plan_limits(config)) {
    // Held while the server is created: a request that arrives meanwhile waits for `server_`.
    std::unique_lock creating(server_mutex_);
    server_ = node.create_service<Request, Response>(
        "/duo/plan",
        [this](const duo::services::RequestHandle& h, const Request& req) { on_request(h, req); });
    creating.unlock();
    cancels_ = node.create_subscription<duo_msgs::msg::PlanCancel>(
        "/duo/plan/cancel", duo::services::QosProfile::reliable(10),
        [this](const duo_msgs::msg::PlanCancel& c) {
          if (pool_.cancel(c.request_id())) log_->info("request {} cancelled", c.request_id());
        });
  }

  ~PlanningEndpoint() { shutdown(); }
  PlanningEndpoint(const PlanningEndpoint&) = delete;
  PlanningEndpoint& operator=(const PlanningEndpoint&) = delete;

  const PlanningPool& pool() const { return pool_; }

  //! /duo/planner/status: the pool's load now and what ended last. From the main loop once a
  //! second and from whichever thread accepted, refused or ended a request.
  void publish_status() {
    duo_msgs::msg::PlannerStatus m;
    m.stamp(duo::services::now_stamp());
    m.workers(static_cast<uint32_t>(pool_.workers()));
    m.running(static_cast<uint32_t>(pool_.running()));
    m.queued(static_cast<uint32_t>(pool_.queued()));
    m.queue_limit(static_cast<uint32_t>(config_.pool.queue_limit));
    {
      std::lock_guard lock(load_mutex_);
      m.accepted(load_.accepted);
      m.refused(load_.refused);
      m.finished(load_.finished);
      m.last_request_id(load_.last_request_id);
      m.last_outcome(load_.last_outcome);
      m.last_seconds(load_.last_seconds);
    }
    status_->publish(m);
  }

  //! Ends every pending request with "shutting down" and makes sure those replies leave.
  //! Idempotent; the destructor calls it too.
  void shutdown() {
    if (done_) return;
    done_ = true;
    log_->info("shutting down: cancelling {} running and {} queued request(s)", pool_.running(),
               pool_.queued());
    pool_.shutdown();
    std::lock_guard lock(server_mutex_);
    if (!server_) return;
    server_->flush(std::chrono::seconds(2));  // the replies reach their clients before we go
    server_.reset();
  }

 private:
  static duo::planner::PlanLimits plan_limits(const duo::planner_service::ServiceConfig& c) {
    duo::planner::PlanLimits limits;
    limits.max_planning_time_s = c.limits.max_planning_time_s;
    limits.max_N = c.limits.max_N;
    return limits;
  }

  // Replies come from worker threads; the server is reset first at shutdown.
  void send(const duo::services::RequestHandle& h, const Response& r) {
    std::shared_ptr<Server> s;
    {
      std::lock_guard lock(server_mutex_);
      s = server_;
    }
    if (s) s->reply(h, r);
  }

  void on_request(const duo::services::RequestHandle& h, const Request& req) {
    const std::string id = req.request_id();
    if (id.empty()) {
      count_refused();
      send(h, error_reply(id, ErrorCode::kBadRequest, "request_id: must not be empty"));
      return;
    }
    duo::core::Scenario scenario;
    try {
      scenario = duo::planner_service::decode_request(req, config_.limits);
    } catch (const duo::planner_service::BadRequest& e) {
      log_->warn("request {} refused: {}", id, e.what());
      count_refused();
      send(h, error_reply(id, ErrorCode::kBadRequest, e.what()));
      return;
    }
    const auto submitted = pool_.submit(id, std::move(scenario), req.max_time(), callbacks(h, id));
    answer_submit(h, req, submitted);
  }

  duo::planner_service::JobCallbacks callbacks(const duo::services::RequestHandle& h,
                                               const std::string& id) {
    duo::planner_service::JobCallbacks callbacks;
    const auto accepted = Clock::now();
    auto last_progress = std::make_shared<Clock::time_point>();
    callbacks.on_progress = [this, id, accepted, last_progress](const duo::planner::Progress& p) {
      const auto now = Clock::now();
      if (now - *last_progress < min_gap_) return;
      *last_progress = now;
      duo_msgs::msg::PlanProgress m;
      m.request_id(id);
      m.stage(duo::planner::to_string(p.stage));
      m.iteration(static_cast<uint32_t>(std::max(0, p.iteration)));
      m.cost(p.cost);
      m.elapsed(std::chrono::duration<double>(now - accepted).count());
      if (p.half_steps > 0) m.message(duo::planner::half_step_progress(p));
      progress_->publish(m);
    };
    callbacks.on_done = [this, h, id, accepted](const duo::core::Plan& plan, JobEnd end,
                                                duo::planner::PlanFailure failure) {
      const auto code = duo::planner_service::error_code_of(plan, end, failure);
      Response r = reply_of(id, plan, code);
      if (end == JobEnd::kShuttingDown) r.message("shutting down");
      send(h, r);
      {
        std::lock_guard lock(load_mutex_);
        ++load_.finished;
        load_.last_request_id = id;
        load_.last_outcome =
            code ? std::string(to_string(*code)) : duo::core::to_string(plan.status);
        load_.last_seconds = std::chrono::duration<double>(Clock::now() - accepted).count();
      }
      if (end != JobEnd::kShuttingDown) publish_status();
    };
    return callbacks;
  }

  void answer_submit(const duo::services::RequestHandle& h, const Request& req,
                     PlanningPool::Submit submitted) {
    const std::string id = req.request_id();
    if (submitted != PlanningPool::Submit::kAccepted) count_refused();
    switch (submitted) {
      case PlanningPool::Submit::kAccepted: {
        log_->info("request {} ({}) accepted", id, req.name());
        duo_msgs::msg::PlanProgress m;
        m.request_id(id);
        m.stage("queued");
        progress_->publish(m);
        {
          std::lock_guard lock(load_mutex_);
          ++load_.accepted;
        }
        publish_status();
        break;
      }
      case PlanningPool::Submit::kBusy:
        log_->warn("request {} refused: busy", id);
        send(h, error_reply(id, ErrorCode::kBusy,
                            "busy: every worker is planning and the queue is full; try again "
                            "later"));
        break;
      case PlanningPool::Submit::kShuttingDown:
        send(h, error_reply(id, ErrorCode::kShuttingDown, "shutting down"));
        break;
      case PlanningPool::Submit::kDuplicateId:
        send(h, error_reply(id, ErrorCode::kBadRequest, "request_id: already being planned"));
        break;
    }
  }

  void count_refused() {
    {
      std::lock_guard lock(load_mutex_);
      ++load_.refused;
    }
    publish_status();
  }

  // What /duo/planner/status counts since start.
  struct Load {
    std::uint64_t accepted{0};
    std::uint64_t refused{0};
    std::uint64_t finished{0};
    std::string last_request_id;
    std::string last_outcome;
    double last_seconds{0};
  };

  std::shared_ptr<spdlog::logger> log_ = duo::log::get("planner_service");
  const duo::planner_service::ServiceConfig config_;
  // Declared before the pool: its workers publish progress until the pool is shut down.
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::PlanProgress>> progress_;
  std::shared_ptr<duo::services::Publisher<duo_msgs::msg::PlannerStatus>> status_;
  std::mutex load_mutex_;
  Load load_;
  const std::chrono::duration<double> min_gap_;
  PlanningPool pool_;
  bool done_{false};
  std::mutex server_mutex_;
  std::shared_ptr<Server> server_;
  std::shared_ptr<duo::services::Subscription<duo_msgs::msg::PlanCancel>> cancels_;
};

int serve(const CLI::App& app, const duo::app::CommonOptions& common) {
  const auto config = duo::planner_service::load_service_config(common.config);
  duo::app::set_default_identity("planner");
  if (duo::app::print_config(app, common, duo::config::to_yaml(config))) return duo::app::kExitOk;
  duo::app::install_signal_handlers();

  duo::services::Node node("planner", "/duo", duo::app::resolve_domain(common.domain));
  PlanningEndpoint endpoint(node, config);
  duo::log::get("planner_service")
      ->info("serving /duo/plan on domain {} with {} worker(s), queue {}", node.domain_id(),
             endpoint.pool().workers(), config.pool.queue_limit);
  duo::app::notify_ready();
  endpoint.publish_status();
  for (int tick = 1; !duo::app::wait_for_shutdown(std::chrono::milliseconds(200)); ++tick) {
    duo::app::notify_watchdog();
    if (tick % 5 == 0) endpoint.publish_status();  // 1 Hz
  }
  duo::app::notify_stopping();
  endpoint.shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TetherDuo planning service: plans PlanTask requests on /duo/plan", "duo-planner"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  return duo::app::run(app, argc, argv, common, [&] { return serve(app, common); });
}
