#pragma once
// The planner units' option checks share one message form: "<unit>: <name> must be
// positive, got <value>".
#include <cmath>
#include <stdexcept>
#include <string>

namespace duo::planner::internal {

//! Throws std::invalid_argument naming `unit` and `name` unless `v` is finite and > 0.
inline void require_positive(const char* unit, const char* name, double v) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string(unit) + ": " + name + " must be positive, got " +
                                std::to_string(v));
  }
}

}  // namespace duo::planner::internal
