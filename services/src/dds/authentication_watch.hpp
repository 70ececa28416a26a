#pragma once
// Which remote participants have not authenticated (DDS Security), told in our log (private to
// the middleware). Fast DDS reports a failed handshake only on the side that checked the
// other's certificate: when a peer with a foreign certificate refuses ours, or never answers,
// this side hears nothing. A participant discovered but not authenticated after a while is
// told here instead, and so is one that left before it ever did.

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "duo/common/log.hpp"

namespace duo::services {

//! The bookkeeping, DDS-free and clock-free so that tests can drive it.
class PendingAuthentications {
 public:
  using Time = std::chrono::steady_clock::time_point;
  //! How long a discovered participant may take to authenticate before it is reported.
  static constexpr std::chrono::seconds kPatience{3};

  //! A participant discovered at `now` (its GUID prefix as Fast DDS prints it, its name).
  void discovered(const std::string& prefix, const std::string& name, Time now);
  //! Authenticated, refused (Fast DDS said so itself), or gone: no longer pending. The line to
  //! log when it was told overdue (it authenticated after all, at `now`), or for one that leaves
  //! when it was pending for a while; else "".
  std::string authenticated(const std::string& prefix, Time now);
  std::string left(const std::string& prefix, Time now);
  //! Discovered and neither authenticated nor gone.
  bool pending(const std::string& prefix) const { return pending_.count(prefix) != 0; }
  //! The lines for the participants pending for kPatience at `now`, each once.
  std::vector<std::string> overdue(Time now);

 private:
  struct Pending {
    std::string name;
    Time since;
    bool told{false};
  };
  std::map<std::string, Pending> pending_;
};

//! PendingAuthentications with a thread that logs the overdue ones (started with the first).
class AuthenticationWatch {
 public:
  explicit AuthenticationWatch(std::shared_ptr<spdlog::logger> log);
  ~AuthenticationWatch();
  AuthenticationWatch(const AuthenticationWatch&) = delete;
  AuthenticationWatch& operator=(const AuthenticationWatch&) = delete;

  void discovered(const std::string& prefix, const std::string& name);
  void authenticated(const std::string& prefix);
  void left(const std::string& prefix);
  bool pending(const std::string& prefix);

 private:
  void run();

  std::shared_ptr<spdlog::logger> log_;
  std::mutex mutex_;
  std::condition_variable cv_;
  PendingAuthentications pending_;
  bool stopping_{false};
  std::thread thread_;
};

}  // namespace duo::services
