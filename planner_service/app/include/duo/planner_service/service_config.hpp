#pragma once
// duo-planner's configuration (deploy/config/duo-planner.yaml).

#include <filesystem>

#include "duo/common/config/fields.hpp"
#include "duo/planner_service/planning_pool.hpp"
#include "duo/planner_service/request_codec.hpp"

namespace duo::planner_service {

struct ServiceConfig {
  PoolConfig pool;
  RequestLimits limits;
  double progress_rate_hz{10.0};  // per request, at most

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    pool.describe(a);  // the pool's settings sit at the top of the file, beside the service's
    a.field("progress_rate_hz", progress_rate_hz, "Hz", Rule::above_up_to(0, 1000),
            "progress messages per request, at most");
    a.section("limits", limits, "a request beyond any of these gets an error reply");
  }
};

//! Reads a config file (empty path: defaults). Unknown keys and values out of range are
//! refused with the file and key path (config::ConfigError).
ServiceConfig load_service_config(const std::filesystem::path& file);

}  // namespace duo::planner_service
