#pragma once
// QoS profiles by name, as topics.md's table uses them.

#include <chrono>
#include <optional>
#include <string>

namespace duo::services {

struct QosProfile {
  enum class Reliability { kBestEffort, kReliable };
  enum class Durability { kVolatile, kTransientLocal };
  enum class History { kKeepLast, kKeepAll };

  Reliability reliability{Reliability::kReliable};
  Durability durability{Durability::kVolatile};
  History history{History::kKeepLast};
  int depth{1};
  //! Expected maximum period between samples; a miss is logged as a warning.
  std::optional<std::chrono::milliseconds> deadline;

  //! Best effort, keep last `depth`: sensor streams (joint_states, odom, pose).
  static QosProfile sensor(int depth = 1);
  //! Reliable, volatile, keep last `depth`: commands and status.
  static QosProfile reliable(int depth = 1);
  //! Reliable, transient local, keep last `depth`: a late joiner gets the last sample (plan).
  static QosProfile latched(int depth = 1);
  //! "sensor" | "reliable" | "latched"; throws std::invalid_argument naming the bad name.
  static QosProfile by_name(const std::string& name, int depth = 1);

  QosProfile& with_deadline(std::chrono::milliseconds d) {
    deadline = d;
    return *this;
  }
  std::string describe() const;  // "reliable, transient local, keep last 1"
  bool operator==(const QosProfile&) const = default;
};

}  // namespace duo::services
