// Request/reply over DDS: first call after start-up, concurrency, timeouts, a dying server,
// domain isolation.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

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

using duo::services::RequestHandle;

Response echo(const Request& req) {
  Response rep;
  rep.request_id(req.request_id());
  rep.status("ok");
  rep.message(req.name());
  return rep;
}

// A server whose handler also gets the server it belongs to (through a weak pointer, which
// avoids a reference cycle).
using ServerHandler = std::function<void(Server&, const RequestHandle&, const Request&)>;
std::shared_ptr<Server> make_server(Node& node, ServerHandler handler) {
  auto self = std::make_shared<std::weak_ptr<Server>>();
  auto server = node.create_service<Request, Response>(
      "/duo/plan", [self, handler](const RequestHandle& h, const Request& req) {
        if (auto s = self->lock()) handler(*s, h, req);
      });
  *self = server;
  return server;
}

// An echo server: replies with the request id and the caller-chosen name.
std::shared_ptr<Server> make_echo_server(Node& node) {
  return make_server(
      node, [](Server& s, const RequestHandle& h, const Request& req) { s.reply(h, echo(req)); });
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
  std::mutex first_bad_mutex;
  std::string first_bad;  // what went wrong with the first bad call
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c) {
    for (int t = 0; t < kThreadsPerClient; ++t) {
      threads.emplace_back([&, c, t] {
        for (int k = t; k < kCalls; k += kThreadsPerClient) {
          const std::string id = "c" + std::to_string(c) + "-" + std::to_string(k);
          const auto r = clients[c]->call(request(id), 20s);
          if (r.ok() && r.reply->request_id() == id && r.reply->message() == "echo-" + id) {
            ++good;
            continue;
          }
          ++bad;
          std::lock_guard lock(first_bad_mutex);
          if (first_bad.empty()) {
            first_bad = id + ": " + (r.ok() ? "the reply of " + r.reply->request_id() : r.message);
          }
        }
      });
    }
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(good.load(), kClients * kCalls);
  EXPECT_EQ(bad.load(), 0) << "first: " << first_bad;
}

// Fast DDS calls a reader's listener with that reader's lock held (and, in one process, from
// inside the client's write). A handler that waited there stalled the discovery that needs the
// lock, here the server's reader matching a second client's writer. That is how reply()'s wait
// for the caller's reply reader used to give up after 2 s and lose the reply, and how stall after
// stall let the participants' leases expire (the FourClients test hung 1 run in 10 or so).
TEST(Service, DiscoveryGoesOnWhileAServerHandlerWaits) {
  duo::test::DomainLease domain;
  Node server_node("planner", "/", domain.id());
  std::atomic<bool> entered{false}, saw_second_client{false};
  auto server =
      make_server(server_node, [&](Server& s, const RequestHandle& h, const Request& req) {
        entered = true;
        saw_second_client = duo::test::wait_until([&] { return s.client_count() >= 2; }, 10s);
        s.reply(h, echo(req));
      });
  Node first_node("operator", "/", domain.id());
  auto first = first_node.create_client<Request, Response>("/duo/plan");
  ASSERT_TRUE(first->wait_for_service(10s));
  ASSERT_TRUE(duo::test::wait_until([&] { return server->client_count() == 1; }, 10s));

  std::optional<duo::services::CallResult<Response>> result;
  std::thread caller([&] { result = first->call(request("first"), 20s); });
  std::unique_ptr<Node> second_node;
  std::shared_ptr<duo::services::ServiceClient<Request, Response>> second;
  if (duo::test::wait_until([&] { return entered.load(); }, 10s)) {
    second_node = std::make_unique<Node>("second", "/", domain.id());
    second = second_node->create_client<Request, Response>("/duo/plan");
  }
  caller.join();
  EXPECT_TRUE(entered.load());
  EXPECT_TRUE(saw_second_client.load())
      << "the server's reader matched no new client while a handler was running";
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->ok()) << result->message;
}

// In one process the client's write hands the request to the server's reader itself. A call
// still ends at its timeout while the handler takes longer: the handler runs on the server's
// own thread, not inside our write.
TEST(Service, CallEndsAtItsTimeoutWhileTheServerHandlerStillRuns) {
  duo::test::DomainLease domain;
  Node server_node("planner", "/", domain.id());
  std::atomic<bool> release{false}, handler_done{false};
  auto server =
      make_server(server_node, [&](Server& s, const RequestHandle& h, const Request& req) {
        duo::test::wait_until([&] { return release.load(); }, 10s);
        handler_done = true;
        s.reply(h, echo(req));
      });
  Node client_node("operator", "/", domain.id());
  auto client = client_node.create_client<Request, Response>("/duo/plan");
  ASSERT_TRUE(client->wait_for_service(10s));
  // Both sides matched, so the request reaches the server's reader within our write.
  ASSERT_TRUE(duo::test::wait_until([&] { return server->client_count() == 1; }, 10s));

  const auto result = client->call(request("slow"), 300ms);
  const bool handler_done_at_return = handler_done.load();
  release = true;
  EXPECT_EQ(result.error, CallError::kTimedOut)
      << duo::services::to_string(result.error) << ": " << result.message;
  EXPECT_FALSE(handler_done_at_return) << "the call waited for the server's handler";
  EXPECT_TRUE(duo::test::wait_until([&] { return handler_done.load(); }, 10s));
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
