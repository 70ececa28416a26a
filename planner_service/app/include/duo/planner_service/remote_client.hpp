#pragma once
// The client side of /duo/plan, as `duo plan --remote` uses it: wait for the service, send the
// scenario, follow its progress, cancel on request, and return the same plan a local run gives.

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"

namespace duo::planner_service {

//! No planning service answered in time: a usage-level error (exit 2).
class NoService : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RemoteProgress {
  std::string stage;
  int iteration{0};
  double cost{0};
  double elapsed_s{0};
  std::string message;  // e.g. "half-steps 8, converged 6, iterations 310" (not yet escaped)
};

struct RemoteOptions {
  int domain_id{0};
  std::chrono::milliseconds timeout{std::chrono::seconds(60)};  // for everything
  std::function<void(const RemoteProgress&)> on_progress;       // from a DDS thread
  //! Polled while waiting; when it turns true the request is cancelled on the server.
  std::function<bool()> should_cancel;
};

//! Plans `scenario` on the service. Returns the service's plan (status ok or infeasible), or
//! an error plan whose message says why (bad request, busy, cancelled, shutting down, server
//! gone, timed out). Throws NoService when no service answers within the timeout.
core::Plan plan_remote(const core::Scenario& scenario, const RemoteOptions& options);

//! A fresh request id: host, process and a counter, unique on the network.
std::string make_request_id();

}  // namespace duo::planner_service
