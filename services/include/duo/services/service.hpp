#pragma once
// Request/reply services as rmw_fastrtps maps them: requests on rq/<name>Request, replies on
// rr/<name>Reply, each reply carrying the request's sample identity as its
// related_sample_identity. The client also puts its reply reader's GUID in the request's
// related_sample_identity, so that a server can wait until its reply writer has matched that
// very reader before it answers: the first call after start-up is never lost. A server's
// handler runs on the server's own thread, never on a DDS thread (request_worker.hpp says why).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "duo/services/endpoint.hpp"
#include "duo/services/request_worker.hpp"

namespace duo::services {

class Node;

enum class CallError {
  kNone,
  kNoServer,    // no server matched within the timeout
  kTimedOut,    // a server was there, but no reply within the timeout
  kServerGone,  // the server left (died or shut down) while the call was pending
  kSendFailed,  // DDS refused to write the request
};
const char* to_string(CallError e);

template <typename Rep>
struct CallResult {
  std::optional<Rep> reply;
  CallError error{CallError::kNone};
  std::string message;  // human-readable, names the service
  bool ok() const { return reply.has_value(); }
};

//! Identifies one request at the server, to reply to it later (from any thread).
struct RequestHandle {
  SampleId request;
  Guid client_reply_reader;
};

namespace detail {
//! Bounded wait of a server for the client's reply reader before replying.
inline constexpr std::chrono::milliseconds kReplyMatchWait{2000};
}  // namespace detail

template <typename Req, typename Rep>
class ServiceServer {
 public:
  //! Runs on the server's own thread, one request at a time in the order they came, holding no
  //! DDS lock. Reply now (server.reply(handle, rep)) or later from any thread: long work
  //! (planning) goes to workers so that the next request need not wait for it.
  using Handler = std::function<void(const RequestHandle&, const Req&)>;

  //! Waits for a handler that is running; requests still queued are dropped (their clients
  //! time out, or see the server gone).
  ~ServiceServer() {
    if (requests_) requests_->close();
    worker_.stop();
  }

  //! Waits (bounded) until our reply writer has matched the reader of the client that asked,
  //! as reply() does first. A server that stamps its reply's send time calls it before taking
  //! the stamp, so that a wait for discovery is not counted as time on the wire.
  bool wait_for_client(const RequestHandle& handle) {
    return replies_->matches().wait_for_peer(handle.client_reply_reader, detail::kReplyMatchWait);
  }

  //! Sends the reply to the one client that asked. Thread-safe. False if it could not be sent.
  bool reply(const RequestHandle& handle, const Rep& response) {
    // The client saw our writer before it called, but discovery is not symmetric in time: our
    // writer may not have matched its reader yet. Wait (bounded) so the reply is not lost.
    replies_->matches().wait_for_peer(handle.client_reply_reader, detail::kReplyMatchWait);
    return replies_->write(&response, handle.request);
  }

  const std::string& name() const { return name_; }
  std::size_t client_count() const { return requests_->matches().count(); }
  //! Waits until the clients have acknowledged every reply sent so far (bounded): call it
  //! before the server goes away, or its last replies may go with it.
  bool flush(std::chrono::milliseconds timeout) {
    return replies_->wait_for_acknowledgments(timeout);
  }

 private:
  friend class Node;
  ServiceServer(std::string name, Handler handler)
      : name_(std::move(name)), handler_(std::move(handler)), worker_(name_) {}

  ReaderEndpoint::SampleHandler sample_handler() {
    // On a DDS thread that holds DDS's locks: only queue the request (a copy: the sample's
    // buffer is reused) for our worker.
    return [this](void* sample, const SampleMeta& meta) {
      RequestHandle handle{meta.identity, meta.related.writer};
      worker_.post([this, handle, request = *static_cast<const Req*>(sample)] {
        handler_(handle, request);
      });
    };
  }
  void attach(std::shared_ptr<WriterEndpoint> replies, std::shared_ptr<ReaderEndpoint> requests) {
    replies_ = std::move(replies);
    requests_ = std::move(requests);
  }

  std::string name_;
  Handler handler_;
  detail::RequestWorker worker_;  // runs handler_
  std::shared_ptr<WriterEndpoint> replies_;
  std::shared_ptr<ReaderEndpoint> requests_;
};

template <typename Req, typename Rep>
class ServiceClient {
 public:
  ~ServiceClient() {
    if (replies_) replies_->close();
  }

  //! True once a server's request reader and reply writer are both matched with us.
  bool wait_for_service(std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    if (!requests_->matches().wait_for(1, timeout)) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    return replies_->matches().wait_for(1, std::max(left, std::chrono::milliseconds(0)));
  }
  bool service_available() const {
    return requests_->matches().count() > 0 && replies_->matches().count() > 0;
  }

  //! Sends a request and blocks for its reply, up to `timeout` in all, whatever becomes of the
  //! request or its reply (lost: kTimedOut). Thread-safe: many threads may call at once, each
  //! gets its own reply.
  CallResult<Rep> call(const Req& request, std::chrono::milliseconds timeout) {
    CallResult<Rep> result;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    if (!wait_for_service(timeout)) {
      result.error = CallError::kNoServer;
      result.message =
          "no server for " + name_ + " answered within " + std::to_string(timeout.count()) + " ms";
      return result;
    }
    auto pending = std::make_shared<Pending>();
    std::uint64_t key = 0;
    {
      // Never hold mutex_ while calling into DDS: its threads take it in our handlers. Writes
      // are serialised so sequence numbers register in order, and a reply that overtakes its
      // registration waits in early_. A call waits for its turn no longer than its deadline.
      std::unique_lock write_lock(write_mutex_, deadline);
      if (!write_lock.owns_lock()) {
        result.error = CallError::kTimedOut;
        result.message = "could not send the request to " + name_ + " within " +
                         std::to_string(timeout.count()) + " ms (other calls were sending)";
        return result;
      }
      SampleId related;  // only its writer: our reply reader, for the server to wait for
      related.writer = replies_->guid();
      SampleId written;
      if (!requests_->write(&request, related, &written)) {
        result.error = CallError::kSendFailed;
        result.message = "could not send the request to " + name_;
        return result;
      }
      key = written.sequence;
      std::lock_guard lock(mutex_);
      registered_up_to_ = key;
      if (auto early = early_.find(key); early != early_.end()) {
        pending->reply = std::move(early->second);
        pending->done = true;
      }
      // Every call before this one has registered: what is left below is no one's.
      early_.erase(early_.begin(), early_.upper_bound(key));
      pending_[key] = pending;
    }
    std::unique_lock lock(mutex_);
    const auto server_gone = [&] { return replies_->matches().count() == 0; };
    const bool done =
        cv_.wait_until(lock, deadline, [&] { return pending->done || server_gone(); });
    pending_.erase(key);
    if (pending->reply) {
      result.reply = std::move(pending->reply);
    } else if (done) {
      result.error = CallError::kServerGone;
      result.message = "the server of " + name_ + " went away before it replied";
    } else {
      result.error = CallError::kTimedOut;
      result.message =
          "no reply from " + name_ + " within " + std::to_string(timeout.count()) + " ms";
    }
    return result;
  }

  const std::string& name() const { return name_; }

 private:
  friend class Node;
  struct Pending {
    bool done{false};
    std::optional<Rep> reply;
  };

  explicit ServiceClient(std::string name) : name_(std::move(name)) {}

  ReaderEndpoint::SampleHandler sample_handler() {
    return [this](void* sample, const SampleMeta& meta) {
      std::lock_guard lock(mutex_);
      // Replies to other clients share the topic: keep only those to our request writer.
      if (!requests_ready_.load() || meta.related.writer != requests_->guid()) return;
      const auto key = meta.related.sequence;
      const auto it = pending_.find(key);
      if (it == pending_.end()) {
        // Either the reply overtook the registration of its call, or it is a late reply to a
        // call that already timed out (dropped).
        if (key > registered_up_to_) early_[key] = *static_cast<const Rep*>(sample);
        return;
      }
      it->second->reply = *static_cast<const Rep*>(sample);
      it->second->done = true;
      cv_.notify_all();
    };
  }

  void attach(std::shared_ptr<WriterEndpoint> requests, std::shared_ptr<ReaderEndpoint> replies) {
    requests_ = std::move(requests);
    replies_ = std::move(replies);
    requests_ready_.store(true);
    // A server that leaves (its reply writer unmatched) fails every pending call at once:
    // wake the callers so they look at the match count.
    replies_->matches().set_on_change([this](std::size_t) {
      std::lock_guard l(mutex_);
      cv_.notify_all();
    });
  }

  std::string name_;
  std::timed_mutex write_mutex_;  // serialises request writes (taken before mutex_)
  std::mutex mutex_;              // guards the maps below; never held across a DDS call
  std::condition_variable cv_;
  std::map<std::uint64_t, std::shared_ptr<Pending>> pending_;
  std::map<std::uint64_t, Rep> early_;
  std::uint64_t registered_up_to_{0};
  std::atomic<bool> requests_ready_{false};  // requests_ is set (replies may come before)
  std::shared_ptr<WriterEndpoint> requests_;
  std::shared_ptr<ReaderEndpoint> replies_;
};

}  // namespace duo::services
