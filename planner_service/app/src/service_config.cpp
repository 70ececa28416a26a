#include "duo/planner_service/service_config.hpp"

namespace duo::planner_service {

ServiceConfig load_service_config(const std::filesystem::path& file) {
  return config::read_file<ServiceConfig>(file);
}

}  // namespace duo::planner_service
