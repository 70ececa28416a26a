#pragma once
// duo-planner's configuration (deploy/config/duo-planner.yaml).

#include <filesystem>

#include "duo/planner_service/planning_pool.hpp"
#include "duo/planner_service/request_codec.hpp"

namespace duo::planner_service {

struct ServiceConfig {
  PoolConfig pool;
  RequestLimits limits;
  double progress_rate_hz{10.0};  // per request, at most
  void validate() const;          // throws std::invalid_argument naming the field
};

//! Reads a config file (empty path: defaults). Unknown keys are errors (config::ConfigError).
ServiceConfig load_service_config(const std::filesystem::path& file);

}  // namespace duo::planner_service
