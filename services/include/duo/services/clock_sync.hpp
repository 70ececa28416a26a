#pragma once
// How far another process's wall clock is from ours, over DDS: NTP's time-stamped exchange
// (RFC 5905) on a request/reply service (duo_msgs/srv/ClockSync). The client stamps its
// request as it sends it (t1); the server stamps its arrival (t2) and its reply (t3); the
// client stamps the reply's arrival (t4). Then
//   offset = ((t2 - t1) + (t3 - t4)) / 2    the server's clock minus the client's
//   delay  = (t4 - t1) - (t3 - t2)          the round trip on the wire
// The offset is exact when both legs take equally long, and off by at most delay / 2 however
// they split it; over K exchanges the one with the smallest delay is kept. Every controller and
// bridge serves it as ~/clock (docs/middleware.md, "Clock offset").

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "duo/services/node.hpp"

namespace duo::services {

//! One exchange; each stamp is a wall-clock time since the epoch, t1 and t4 on the client's
//! clock, t2 and t3 on the server's.
struct ClockSample {
  std::chrono::nanoseconds t1{0};  // the client sent the request
  std::chrono::nanoseconds t2{0};  // the server received it
  std::chrono::nanoseconds t3{0};  // the server sent its reply
  std::chrono::nanoseconds t4{0};  // the client received the reply
  //! The server's clock minus the client's: ((t2 - t1) + (t3 - t4)) / 2.
  std::chrono::nanoseconds offset() const { return ((t2 - t1) + (t3 - t4)) / 2; }
  //! The round trip without the server's own time: (t4 - t1) - (t3 - t2).
  std::chrono::nanoseconds delay() const { return (t4 - t1) - (t3 - t2); }
};

//! The exchange with the smallest delay, among those that make sense (delay >= 0, the server
//! not replying before it received: a clock stepped mid-exchange breaks that); nullopt when
//! none does. Ties: the earliest.
std::optional<ClockSample> best_clock_sample(const std::vector<ClockSample>& samples);

struct ClockEstimate {
  std::string service;                     // the service asked, e.g. /duo/left/controller/clock
  std::chrono::nanoseconds offset{0};      // its clock minus ours (> 0: it is ahead)
  std::chrono::nanoseconds round_trip{0};  // the delay of the exchange used
  int samples{0};                          // exchanges that were answered and made sense
  std::string error;                       // empty on success, else why not (names the service)

  bool ok() const { return error.empty(); }
  //! The offset's error bound: whatever the two legs' split, |true - offset| <= round_trip / 2.
  std::chrono::nanoseconds uncertainty() const { return round_trip / 2; }
  double offset_ms() const { return std::chrono::duration<double, std::milli>(offset).count(); }
  double round_trip_ms() const {
    return std::chrono::duration<double, std::milli>(round_trip).count();
  }
};

//! The estimate from `samples` (DDS-free): the best exchange's offset and delay; an error
//! naming `service` when none made sense.
ClockEstimate estimate_from_samples(const std::string& service,
                                    const std::vector<ClockSample>& samples);

//! Asks `service` (a ClockSync server, e.g. "/duo/left/controller/clock") `samples` times, one
//! after the other, all within `timeout` (discovery included), stamping with wall_clock_now();
//! an exchange unanswered within a quarter of `timeout` is given up and the next one asked.
//! Returns the estimate of the exchanges answered by then (at least one), or an error naming
//! the service: no server within the timeout, no reply, none that made sense. `samples` below
//! 1 counts as 1. Blocks the calling thread; thread-safe (each call has its own client).
ClockEstimate estimate_clock_offset(Node& node, const std::string& service, int samples,
                                    std::chrono::milliseconds timeout);

//! The server side: answers every ClockSync request at once from the server's thread,
//! stamping t2 as its handler starts (the hop from the DDS thread counts as time on the wire,
//! so it is within the delay bound) and t3 just before the reply (after waiting for the
//! client's reader, so that a discovery wait is not taken for time on the wire).
class ClockServer {
 public:
  using Request = duo_msgs::srv::ClockSync_Request;
  using Response = duo_msgs::srv::ClockSync_Response;
  //! Serves `name` on `node`; the default "~/clock" is <node>/clock, e.g.
  //! /duo/left/controller/clock.
  explicit ClockServer(Node& node, const std::string& name = "~/clock");
  const std::string& name() const;

 private:
  void on_request(const RequestHandle& handle, const Request& request);
  std::string node_;  // fully qualified, for the replies
  std::mutex mutex_;  // held while the server is created: an early request waits for it
  std::shared_ptr<ServiceServer<Request, Response>> server_;
};

}  // namespace duo::services
