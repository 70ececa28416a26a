#include "duo/services/clock_sync.hpp"

#include <algorithm>

#include "duo/services/time.hpp"

namespace duo::services {
namespace {

std::chrono::nanoseconds since_epoch(const builtin_interfaces::msg::Time& t) {
  return std::chrono::seconds(t.sec()) + std::chrono::nanoseconds(t.nanosec());
}

std::chrono::nanoseconds wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(wall_clock_now().time_since_epoch());
}

}  // namespace

std::optional<ClockSample> best_clock_sample(const std::vector<ClockSample>& samples) {
  std::optional<ClockSample> best;
  for (const ClockSample& s : samples) {
    if (s.delay().count() < 0 || s.t3 < s.t2 || s.t4 < s.t1) continue;
    if (!best || s.delay() < best->delay()) best = s;
  }
  return best;
}

ClockEstimate estimate_from_samples(const std::string& service,
                                    const std::vector<ClockSample>& samples) {
  ClockEstimate e;
  e.service = service;
  const auto best = best_clock_sample(samples);
  e.samples =
      static_cast<int>(std::count_if(samples.begin(), samples.end(), [](const ClockSample& s) {
        return s.delay().count() >= 0 && s.t3 >= s.t2 && s.t4 >= s.t1;
      }));
  if (!best) {
    e.error = samples.empty()
                  ? "no exchange with " + service
                  : "none of the " + std::to_string(samples.size()) + " exchanges with " + service +
                        " made sense (a clock stepped meanwhile?)";
    return e;
  }
  e.offset = best->offset();
  e.round_trip = best->delay();
  return e;
}

ClockEstimate estimate_clock_offset(Node& node, const std::string& service, int samples,
                                    std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  const auto left = [&] {
    return std::max(std::chrono::milliseconds(0),
                    std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
  };
  auto client = node.create_client<ClockServer::Request, ClockServer::Response>(service);
  ClockEstimate failed;
  failed.service = client->name();
  if (!client->wait_for_service(timeout)) {
    failed.error = "no clock service " + client->name() + " answered within " +
                   std::to_string(timeout.count()) + " ms";
    return failed;
  }
  std::vector<ClockSample> exchanges;
  std::string last_error;
  // One exchange may wait for at most a quarter of the timeout (or what is left): a request or
  // reply lost on a bad link, or sent before the server's reply writer matched us, is asked
  // again instead of taking the whole budget with it.
  const auto slice = std::max(std::chrono::milliseconds(100), timeout / 4);
  for (int i = 0; i < std::max(1, samples); ++i) {
    const auto budget = std::min(left(), slice);
    if (budget.count() == 0) break;
    ClockServer::Request request;
    request.client(node.fully_qualified_name());
    ClockSample s;
    s.t1 = wall_now_ns();
    request.client_send() = to_stamp(std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(s.t1)));
    const auto result = client->call(request, budget);
    s.t4 = wall_now_ns();
    if (!result.ok()) {
      last_error = result.message;
      if (result.error != CallError::kTimedOut) break;  // gone, or cannot send: no use retrying
      continue;
    }
    // A reply to an earlier, timed-out request of ours is dropped by the client; still, keep
    // only replies that echo this request's stamp.
    if (since_epoch(result.reply->client_send()) != s.t1) continue;
    s.t2 = since_epoch(result.reply->server_receive());
    s.t3 = since_epoch(result.reply->server_send());
    exchanges.push_back(s);
  }
  if (exchanges.empty()) {
    failed.error = last_error.empty() ? "no reply from " + client->name() : last_error;
    return failed;
  }
  ClockEstimate e = estimate_from_samples(client->name(), exchanges);
  return e;
}

ClockServer::ClockServer(Node& node, const std::string& name) : node_(node.fully_qualified_name()) {
  std::lock_guard creating(mutex_);
  server_ = node.create_service<Request, Response>(
      name, [this](const RequestHandle& h, const Request& req) { on_request(h, req); });
}

const std::string& ClockServer::name() const { return server_->name(); }

void ClockServer::on_request(const RequestHandle& handle, const Request& request) {
  Response response;
  response.server_receive() = now_stamp();
  response.client_send() = request.client_send();
  response.server(node_);
  std::lock_guard lock(mutex_);
  server_->wait_for_client(handle);
  response.server_send() = now_stamp();
  server_->reply(handle, response);
}

}  // namespace duo::services
