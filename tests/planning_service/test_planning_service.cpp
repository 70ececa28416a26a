// The planning service as real processes on loopback DDS, each test on its own domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "duo/core/plan_json.hpp"
#include "duo/planner/planner.hpp"
#include "duo/planner_service/remote_client.hpp"
#include "duo/planner_service/request_codec.hpp"
#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
using duo::core::Plan;
using duo::core::PlanStatus;
using duo::planner_service::plan_remote;
using duo::planner_service::RemoteOptions;

std::string scenario_path(const std::string& name) {
  return std::string(DUO_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

duo::core::Scenario load(const std::string& name) {
  return duo::core::load_scenario(scenario_path(name));
}

// A small, quick task: open-3 with few points and a fixed net.
duo::core::Scenario quick(double net_length = 1.45) {
  auto s = load("open-3");
  s.net.length = net_length;
  s.planner.N = 120;
  duo::core::validate_and_finish(s, "open-3");
  return s;
}

// Everything but the timings, which differ from run to run.
void expect_same_plan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.net_length, b.net_length);
  EXPECT_EQ(a.d_min, b.d_min);
  EXPECT_EQ(a.d_rest, b.d_rest);
  EXPECT_EQ(a.left, b.left);
  EXPECT_EQ(a.right, b.right);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.net_search, b.net_search);
  EXPECT_EQ(a.optimizer, b.optimizer);
  EXPECT_EQ(a.violations, b.violations);
  EXPECT_EQ(a.feasible, b.feasible);
}

class PlanningService : public ::testing::Test {
 protected:
  void start(int workers = 2, int queue = 4) {
    config_ = "/tmp/duo-planner-test-" + std::to_string(domain_.id()) + ".yaml";
    std::ofstream(config_) << "workers: " << workers << "\nqueue_limit: " << queue << "\n";
    service_ = std::make_unique<duo::test::Process>(
        std::vector<std::string>{duo::test::bin("duo-planner"), "--domain",
                                 std::to_string(domain_.id()), "--config", config_});
  }
  void TearDown() override {
    if (service_) {
      service_->signal(SIGTERM);
      EXPECT_EQ(service_->wait(20s), std::optional<int>(0)) << service_->err();
    }
    std::remove(config_.c_str());
  }
  // Plans a long task (paper-sim) remotely and, once the service is working on it, does
  // `meanwhile` to the service; returns what the client got.
  Plan plan_long_task_and(const std::function<void()>& meanwhile) {
    Plan result;
    std::atomic<bool> started{false};
    std::thread client([&] {
      auto o = options(60s);
      o.on_progress = [&](const auto& p) { started = started || p.stage != "queued"; };
      result = plan_remote(load("paper-sim"), o);
    });
    const bool working = duo::test::wait_until([&] { return started.load(); }, 60s);
    EXPECT_TRUE(working) << "the service never started on the task";
    meanwhile();
    client.join();
    return result;
  }
  RemoteOptions options(std::chrono::milliseconds timeout = 120s) {
    RemoteOptions o;
    o.domain_id = domain_.id();
    o.timeout = timeout;
    return o;
  }

  duo::test::DomainLease domain_;
  std::string config_;
  std::unique_ptr<duo::test::Process> service_;
};

TEST_F(PlanningService, RemotePlanIsTheLocalPlan) {
  start();
  // lab-8 with its net fixed, so the suite stays quick; the auto search runs the same code.
  auto scenario = load("lab-8");
  scenario.net.length = 1.45;
  duo::core::validate_and_finish(scenario, "lab-8");
  const Plan local = duo::planner::plan(scenario);
  std::atomic<int> reports{0};
  std::mutex mutex;
  std::string last_message;
  auto o = options();
  o.on_progress = [&](const auto& p) {
    ++reports;
    std::lock_guard lock(mutex);
    if (!p.message.empty()) last_message = p.message;
  };
  const Plan remote = plan_remote(scenario, o);
  expect_same_plan(remote, local);
  EXPECT_GT(reports.load(), 0) << "no progress reached the client";
  ASSERT_EQ(remote.optimizer.half_steps.size(), 8u);
  // Progress is sent at most at the service's rate, so the client may not see the last
  // half-step's; what it saw has the form of the report.
  std::lock_guard lock(mutex);
  EXPECT_THAT(last_message, ::testing::MatchesRegex("half-steps [1-8], converged [0-8], "
                                                    "iterations [0-9]+"));
}

TEST_F(PlanningService, ThreeClientsAtOnceEachGetTheirOwnPlan) {
  start(2, 4);
  const double lengths[] = {1.2, 1.45, 1.7};
  std::vector<Plan> plans(3);
  std::vector<std::thread> clients;
  for (int i = 0; i < 3; ++i) {
    clients.emplace_back([&, i] { plans[i] = plan_remote(quick(lengths[i]), options()); });
  }
  for (auto& c : clients) c.join();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(plans[i].status, PlanStatus::kError) << plans[i].message;
    EXPECT_EQ(plans[i].net_length, lengths[i]);
    expect_same_plan(plans[i], duo::planner::plan(quick(lengths[i])));
  }
}

TEST_F(PlanningService, CancelFreesTheWorker) {
  start(1, 2);
  // A long job (paper-sim, net length estimated) on the only worker, cancelled at its first
  // progress report; a quick job queued behind it must then be served.
  std::atomic<bool> cancel{false};
  Plan long_plan;
  std::thread long_client([&] {
    auto o = options();
    o.on_progress = [&](const auto& p) {
      if (p.stage != "queued") cancel = true;
    };
    o.should_cancel = [&] { return cancel.load(); };
    long_plan = plan_remote(load("paper-sim"), o);
  });
  ASSERT_TRUE(duo::test::wait_until([&] { return cancel.load(); }, 60s));
  const auto t0 = std::chrono::steady_clock::now();
  const Plan quick_plan = plan_remote(quick(), options());
  long_client.join();
  EXPECT_EQ(long_plan.status, PlanStatus::kError);
  EXPECT_NE(long_plan.message.find("cancelled"), std::string::npos) << long_plan.message;
  EXPECT_NE(quick_plan.status, PlanStatus::kError) << quick_plan.message;
  (void)t0;
}

TEST_F(PlanningService, HostileRequestsGetErrorsAndTheServiceKeepsServing) {
  start();
  duo::services::Node node("hostile", "/", domain_.id());
  auto client =
      node.create_client<duo_msgs::srv::PlanTask_Request, duo_msgs::srv::PlanTask_Response>(
          "/duo/plan");
  ASSERT_TRUE(client->wait_for_service(20s)) << service_->err();
  const auto good = duo::planner_service::encode_request(quick(), "good");

  auto wrong_size = good;
  wrong_size.request_id("wrong-size");
  wrong_size.grid().data().resize(10);
  auto nan = good;
  nan.request_id("nan");
  nan.objects()[0].x(std::nan(""));
  auto billion = good;
  billion.request_id("billion");
  billion.grid().info().width(40000);
  billion.grid().info().height(25000);
  auto huge_n = good;
  huge_n.request_id("huge-n");
  huge_n.n_points(10'000'000);

  for (const auto* bad : {&wrong_size, &nan, &billion, &huge_n}) {
    const auto r = client->call(*bad, 20s);
    ASSERT_TRUE(r.ok()) << bad->request_id() << ": " << r.message;
    EXPECT_EQ(r.reply->status(), "error") << bad->request_id();
    EXPECT_EQ(r.reply->error_code(), "bad_request") << bad->request_id();
    EXPECT_EQ(r.reply->request_id(), bad->request_id());
    EXPECT_FALSE(r.reply->message().empty());
  }
  const auto r = client->call(good, 120s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NE(r.reply->status(), "error") << r.reply->message();
  EXPECT_FALSE(r.reply->plan_json().empty());
}

TEST_F(PlanningService, BeyondTheQueueRequestsAreRefusedBusy) {
  start(1, 0);
  std::atomic<bool> cancel{false};
  std::thread first([&] {
    auto o = options();
    o.should_cancel = [&] { return cancel.load(); };
    plan_remote(load("paper-sim"), o);
  });
  // Wait until the only worker is taken (the first request has reported progress).
  duo::services::Node node("watcher", "/", domain_.id());
  std::atomic<bool> working{false};
  auto progress = node.create_subscription<duo_msgs::msg::PlanProgress>(
      "/duo/plan/progress", duo::services::QosProfile::reliable(10),
      [&](const duo_msgs::msg::PlanProgress& p) { working = working || p.stage() != "queued"; });
  ASSERT_TRUE(duo::test::wait_until([&] { return working.load(); }, 60s));
  const Plan refused = plan_remote(quick(), options());
  cancel = true;
  first.join();
  EXPECT_EQ(refused.status, PlanStatus::kError);
  EXPECT_NE(refused.message.find("busy"), std::string::npos) << refused.message;
}

// /duo/planner/status (what `duo status` shows): the pool's size at start, then what it did.
TEST_F(PlanningService, StatusSaysItsLoadAndWhatEndedLast) {
  start(2, 4);
  duo::services::Node node("watcher", "/", domain_.id());
  std::mutex mutex;
  std::optional<duo_msgs::msg::PlannerStatus> last;
  auto status = node.create_subscription<duo_msgs::msg::PlannerStatus>(
      "/duo/planner/status", duo::services::QosProfile::reliable(1),
      [&](const duo_msgs::msg::PlannerStatus& m) {
        std::lock_guard lock(mutex);
        last = m;
      });
  const auto seen = [&](const std::function<bool(const duo_msgs::msg::PlannerStatus&)>& is) {
    return duo::test::wait_until(
        [&] {
          std::lock_guard lock(mutex);
          return last && is(*last);
        },
        60s);
  };
  EXPECT_TRUE(seen([](const auto& m) {
    return m.workers() == 2 && m.queue_limit() == 4 && m.accepted() == 0 && m.running() == 0;
  }));
  const Plan planned = plan_remote(quick(), options());
  ASSERT_NE(planned.status, PlanStatus::kError) << planned.message;
  EXPECT_TRUE(seen([](const auto& m) {
    return m.accepted() == 1 && m.finished() == 1 && m.refused() == 0 && m.running() == 0 &&
           !m.last_request_id().empty() && m.last_seconds() > 0;
  }));
  std::lock_guard lock(mutex);
  EXPECT_EQ(last->last_outcome(), duo::core::to_string(planned.status));
}

TEST_F(PlanningService, KillingTheServiceMidRequestGivesTheClientAnError) {
  start(1, 2);
  const Plan result = plan_long_task_and([&] { service_->signal(SIGKILL); });
  service_.reset();
  EXPECT_EQ(result.status, PlanStatus::kError);
  EXPECT_NE(result.message.find("went away"), std::string::npos) << result.message;
}

TEST_F(PlanningService, SigtermRepliesShuttingDownToWorkInFlight) {
  start(1, 2);
  const Plan result = plan_long_task_and([&] { service_->signal(SIGTERM); });
  EXPECT_EQ(service_->wait(20s), std::optional<int>(0)) << service_->err();
  service_.reset();
  EXPECT_EQ(result.status, PlanStatus::kError);
  EXPECT_NE(result.message.find("shutting down"), std::string::npos) << result.message;
}

// Everything but the timings of two plan files.
std::string without_timing(const std::string& file) {
  auto p = duo::core::load_plan(file);
  p.timing = {};
  return duo::core::plan_to_json(p);
}

TEST_F(PlanningService, DuoPlanRemoteWritesTheSamePlanFileAsALocalPlan) {
  start();
  const std::string d = std::to_string(domain_.id());
  const std::string remote = "/tmp/duo-remote-" + d + ".json";
  const std::string local = "/tmp/duo-local-" + d + ".json";
  const auto r =
      duo::test::run({duo::test::bin("duo"), "plan", scenario_path("open-3"), "--N", "120",
                      "--remote", "--timeout", "120", "--out", remote, "--domain", d},
                     180s);
  const auto l = duo::test::run(
      {duo::test::bin("duo"), "plan", scenario_path("open-3"), "--N", "120", "--out", local}, 180s);
  EXPECT_EQ(r.exit_code, l.exit_code) << r.err;
  EXPECT_NE(r.err.find("remote"), std::string::npos) << "no progress printed: " << r.err;
  EXPECT_EQ(without_timing(remote), without_timing(local));
  std::remove(remote.c_str());
  std::remove(local.c_str());
}

TEST_F(PlanningService, ServiceListAndCall) {
  start();
  const std::string d = std::to_string(domain_.id());
  const auto list =
      duo::test::run({duo::test::bin("duo"), "service", "list", "--wait", "3", "--domain", d}, 30s);
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("/duo/plan  [duo_msgs/srv/PlanTask]  served by /duo/planner"),
            std::string::npos)
      << list.out;
  const auto call = duo::test::run({duo::test::bin("duo"), "service", "call", "/duo/plan",
                                    scenario_path("open-3"), "--domain", d, "--timeout", "120"},
                                   180s);
  EXPECT_NE(call.exit_code, 2) << call.err;
  EXPECT_NE(call.out.find("open-3: "), std::string::npos) << call.out;
}

TEST_F(PlanningService, CtrlCOnDuoPlanRemoteCancelsTheRequestOnTheServer) {
  start(1, 0);
  const std::string d = std::to_string(domain_.id());
  duo::test::Process plan(
      {duo::test::bin("duo"), "plan", scenario_path("paper-sim"), "--remote", "--domain", d});
  ASSERT_TRUE(duo::test::wait_until(
      [&] {
        return plan.err().find("remote optimize") != std::string::npos ||
               plan.err().find("remote centerline") != std::string::npos ||
               plan.err().find("remote baseline") != std::string::npos ||
               plan.err().find("remote net_search") != std::string::npos;
      },
      60s))
      << plan.err();
  plan.signal(SIGINT);
  EXPECT_EQ(plan.wait(20s), std::optional<int>(2)) << plan.out() << plan.err();
  EXPECT_NE(plan.out().find("cancelled"), std::string::npos) << plan.out();
  // The only worker is free again: a quick request is served, not refused busy.
  const Plan next = plan_remote(quick(), options());
  EXPECT_NE(next.status, PlanStatus::kError) << next.message;
}

TEST(PlanningServiceClient, DuoPlanRemoteWithNoServiceExitsTwoNamingTheDomain) {
  duo::test::DomainLease domain;
  const auto r = duo::test::run({duo::test::bin("duo"), "plan", scenario_path("open-3"), "--remote",
                                 "--timeout", "1.5", "--domain", std::to_string(domain.id())},
                                30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("domain " + std::to_string(domain.id())), std::string::npos) << r.err;
}

TEST(PlanningServiceClient, NoServiceIsAClearErrorWithinTheTimeout) {
  duo::test::DomainLease domain;
  RemoteOptions o;
  o.domain_id = domain.id();
  o.timeout = 1500ms;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    plan_remote(quick(), o);
    FAIL() << "planned without a service";
  } catch (const duo::planner_service::NoService& e) {
    EXPECT_NE(std::string(e.what()).find("domain " + std::to_string(domain.id())),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
}

}  // namespace
