#include "authentication_watch.hpp"

namespace duo::services {

namespace {

constexpr std::chrono::seconds kLeftAfter{1};  // a peer pending this long that leaves is told

std::string who(const std::string& prefix, const std::string& name) {
  return "participant " + prefix + " (\"" + name + "\")";
}

}  // namespace

void PendingAuthentications::discovered(const std::string& prefix, const std::string& name,
                                        Time now) {
  pending_.try_emplace(prefix, Pending{name, now});
}

std::string PendingAuthentications::authenticated(const std::string& prefix, Time now) {
  const auto it = pending_.find(prefix);
  if (it == pending_.end()) return "";
  const Pending p = it->second;
  pending_.erase(it);
  if (!p.told) return "";
  const double s = std::chrono::duration<double>(now - p.since).count();
  return who(prefix, p.name) + " authenticated after all, " + std::to_string(s).substr(0, 4) +
         " s after it was discovered";
}

std::string PendingAuthentications::left(const std::string& prefix, Time now) {
  const auto it = pending_.find(prefix);
  if (it == pending_.end()) return "";
  const Pending p = it->second;
  pending_.erase(it);
  if (p.told || now - p.since < kLeftAfter) return "";
  return who(prefix, p.name) + " left without having authenticated: it got none of our data";
}

std::vector<std::string> PendingAuthentications::overdue(Time now) {
  std::vector<std::string> lines;
  for (auto& [prefix, p] : pending_) {
    if (p.told || now - p.since < kPatience) continue;
    p.told = true;
    lines.push_back(who(prefix, p.name) + " has not authenticated " +
                    std::to_string(kPatience.count()) +
                    " s after it was discovered (no certificate of this keystore's identity CA, "
                    "no permissions of its permissions CA, or it refused ours): it gets none of "
                    "our data");
  }
  return lines;
}

AuthenticationWatch::AuthenticationWatch(std::shared_ptr<spdlog::logger> log)
    : log_(std::move(log)), thread_([this] { run(); }) {}

AuthenticationWatch::~AuthenticationWatch() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void AuthenticationWatch::discovered(const std::string& prefix, const std::string& name) {
  std::lock_guard lock(mutex_);
  pending_.discovered(prefix, name, std::chrono::steady_clock::now());
}

void AuthenticationWatch::authenticated(const std::string& prefix) {
  std::string line;
  {
    std::lock_guard lock(mutex_);
    line = pending_.authenticated(prefix, std::chrono::steady_clock::now());
  }
  if (!line.empty()) log_->info("{}", line);
}

void AuthenticationWatch::left(const std::string& prefix) {
  std::string line;
  {
    std::lock_guard lock(mutex_);
    line = pending_.left(prefix, std::chrono::steady_clock::now());
  }
  if (!line.empty()) log_->warn("{}", line);
}

bool AuthenticationWatch::pending(const std::string& prefix) {
  std::lock_guard lock(mutex_);
  return pending_.pending(prefix);
}

void AuthenticationWatch::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    cv_.wait_for(lock, std::chrono::milliseconds(500));
    for (const auto& line : pending_.overdue(std::chrono::steady_clock::now())) {
      log_->warn("{}", line);
    }
  }
}

}  // namespace duo::services
