#include "duo/services/qos.hpp"

#include <stdexcept>

namespace duo::services {

QosProfile QosProfile::sensor(int depth) {
  QosProfile q;
  q.reliability = Reliability::kBestEffort;
  q.depth = depth;
  return q;
}

QosProfile QosProfile::reliable(int depth) {
  QosProfile q;
  q.depth = depth;
  return q;
}

QosProfile QosProfile::latched(int depth) {
  QosProfile q;
  q.durability = Durability::kTransientLocal;
  q.depth = depth;
  return q;
}

QosProfile QosProfile::by_name(const std::string& name, int depth) {
  if (name == "sensor") return sensor(depth);
  if (name == "reliable") return reliable(depth);
  if (name == "latched") return latched(depth);
  throw std::invalid_argument("unknown QoS profile '" + name +
                              "' (expected sensor|reliable|latched)");
}

std::string QosProfile::describe() const {
  std::string s = reliability == Reliability::kReliable ? "reliable" : "best effort";
  s += durability == Durability::kTransientLocal ? ", transient local" : ", volatile";
  s += history == History::kKeepAll ? ", keep all" : ", keep last " + std::to_string(depth);
  if (deadline) s += ", deadline " + std::to_string(deadline->count()) + " ms";
  return s;
}

}  // namespace duo::services
