// Request/reply over DDS: first call after start-up, concurrency, timeouts, a dying server,
// domain isolation.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "duo/services/node.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {

using namespace std::chrono_literals;
using duo::services::CallError;
using duo::services::Node;
using Request = duo_msgs::srv::PlanTask_Request;
using Response = duo_msgs::srv::PlanTask_Response;
using Server = duo::services::ServiceServer<Request, Response>;

// An echo server: replies with the request id and the caller-chosen name.
std::shared_ptr<Server> make_echo_server(Node& node) {
  // The handler needs the server it belongs to; a weak pointer avoids a reference cycle.
  auto self = std::make_shared<std::weak_ptr<Server>>();
  auto server = node.create_service<Request, Response>(
      "/duo/plan", [self](const duo::services::RequestHandle& h, const Request& req) {
        Response rep;
        rep.request_id(req.request_id());
        rep.status("ok");
        rep.message(req.name());
        if (auto s = self->lock()) s->reply(h, rep);
      });
  *self = server;
  return server;
}

Request request(const std::string& id) {
  Request r;
  r.request_id(id);
  r.name("echo-" + id);
  return r;
}

TEST(Service, FirstCallRightAfterStartUpSucceeds) {
  duo::test::DomainLease domain;
  Node server_node("planner", "/", domain.id());
  auto server = make_echo_server(server_node);
  Node client_node("operator", "/", domain.id());
  auto client = client_node.create_client<Request, Response>("/duo/plan");
  ASSERT_TRUE(client->wait_for_service(10s));
  const auto result = client->call(request("first"), 5s);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.reply->request_id(), "first");
  EXPECT_EQ(result.reply->message(), "echo-first");
}

TEST(Service, FourClientsOfAHundredConcurrentCallsEachGetTheirOwnReplies) {
  duo::test::DomainLease domain;
  Node server_node("planner", "/", domain.id());
  auto server = make_echo_server(server_node);

  constexpr int kClients = 4;
  constexpr int kCalls = 100;
  constexpr int kThreadsPerClient = 10;
  std::vector<std::unique_ptr<Node>> nodes;
  std::vector<std::shared_ptr<duo::services::ServiceClient<Request, Response>>> clients;
  for (int c = 0; c < kClients; ++c) {
    nodes.push_back(std::make_unique<Node>("client" + std::to_string(c), "/", domain.id()));
    clients.push_back(nodes.back()->create_client<Request, Response>("/duo/plan"));
  }
  for (auto& c : clients) ASSERT_TRUE(c->wait_for_service(10s));

  std::atomic<int> good{0}, bad{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c) {
    for (int t = 0; t < kThreadsPerClient; ++t) {
      threads.emplace_back([&, c, t] {
        for (int k = t; k < kCalls; k += kThreadsPerClient) {
          const std::string id = "c" + std::to_string(c) + "-" + std::to_string(k);
          const auto r = clients[c]->call(request(id), 20s);
          (r.ok() && r.reply->request_id() == id && r.reply->message() == "echo-" + id ? good
                                                                                       : bad)++;
        }
      });
    }
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(good.load(), kClients * kCalls);
  EXPECT_EQ(bad.load(), 0);
}

TEST(Service, CallWithNoServerTimesOutWithAnError) {
  duo::test::DomainLease domain;
  Node client_node("operator", "/", domain.id());
  auto client = client_node.create_client<Request, Response>("/duo/plan");
  const auto result = client->call(request("lonely"), 300ms);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.error, CallError::kNoServer);
  EXPECT_NE(result.message.find("/duo/plan"), std::string::npos) << result.message;
}

TEST(Service, ServerThatNeverRepliesTimesOut) {
  duo::test::DomainLease domain;
  Node server_node("planner", "/", domain.id());
  std::atomic<int> seen{0};
  auto server = server_node.create_service<Request, Response>(
      "/duo/plan", [&](const duo::services::RequestHandle&, const Request&) { ++seen; });
  Node client_node("operator", "/", domain.id());
  auto client = client_node.create_client<Request, Response>("/duo/plan");
  ASSERT_TRUE(client->wait_for_service(10s));
  const auto result = client->call(request("ignored"), 500ms);
  EXPECT_EQ(result.error, CallError::kTimedOut);
  EXPECT_EQ(seen.load(), 1);
}

TEST(Service, ServerKilledMidCallGivesTheClientAnErrorNotAHang) {
  duo::test::DomainLease domain;
  // A real server process that takes requests and never answers them.
  duo::test::Process server({std::string(DUO_TEST_BIN_DIR) + "/services_silent_server", "--domain",
                             std::to_string(domain.id())});
  Node client_node("operator", "/", domain.id());
  auto client = client_node.create_client<Request, Response>("/duo/plan");
  ASSERT_TRUE(client->wait_for_service(10s)) << server.err();

  std::optional<duo::services::CallResult<Response>> result;
  std::thread caller([&] { result = client->call(request("doomed"), 30s); });
  ASSERT_TRUE(duo::test::wait_until(
      [&] { return server.out().find("request doomed") != std::string::npos; }, 10s));
  server.signal(SIGKILL);
  caller.join();
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->error, CallError::kServerGone) << result->message;
}

TEST(Service, TwoDomainsDoNotSeeEachOther) {
  duo::test::DomainLease a, b;
  Node server_node("planner", "/", a.id());
  auto server = make_echo_server(server_node);
  Node near_node("near", "/", a.id());
  Node far_node("far", "/", b.id());
  auto near_client = near_node.create_client<Request, Response>("/duo/plan");
  auto far_client = far_node.create_client<Request, Response>("/duo/plan");
  // Once the same-domain client sees the server, discovery has had its time.
  ASSERT_TRUE(near_client->wait_for_service(10s));
  EXPECT_FALSE(far_client->wait_for_service(2s));
  EXPECT_EQ(far_client->call(request("x"), 200ms).error, CallError::kNoServer);
}

}  // namespace
