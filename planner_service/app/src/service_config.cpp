#include "duo/planner_service/service_config.hpp"

#include <stdexcept>

#include "duo/common/config.hpp"

namespace duo::planner_service {

void ServiceConfig::validate() const {
  pool.validate();
  limits.validate();
  if (!(progress_rate_hz > 0)) throw std::invalid_argument("progress_rate_hz must be > 0");
}

ServiceConfig load_service_config(const std::filesystem::path& file) {
  ServiceConfig c;
  auto root = config::load_section_file(file);
  root.read("workers", c.pool.workers);
  root.read("queue_limit", c.pool.queue_limit);
  root.read("progress_rate_hz", c.progress_rate_hz);
  auto limits = root.section("limits");
  int max_cells = static_cast<int>(c.limits.max_grid_cells);
  limits.read("max_grid_cells", max_cells);
  if (max_cells <= 0) limits.fail("max_grid_cells", "must be positive");
  c.limits.max_grid_cells = static_cast<std::size_t>(max_cells);
  limits.read("max_objects", c.limits.max_objects);
  limits.read("max_obstacles", c.limits.max_obstacles);
  limits.read("max_N", c.limits.max_N);
  limits.read("max_iterations", c.limits.max_iterations);
  limits.read("max_planning_time_s", c.limits.max_planning_time_s);
  limits.finish();
  root.finish();
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(file.string(), "", e.what());
  }
  return c;
}

}  // namespace duo::planner_service
