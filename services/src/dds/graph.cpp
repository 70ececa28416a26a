#include "duo/services/graph.hpp"

namespace duo::services {
namespace {
bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
}  // namespace

std::string topic_to_dds(const std::string& ros_topic) {
  return "rt" + ros_topic;  // "/duo/left/odom" -> "rt/duo/left/odom"
}

std::string dds_to_topic(const std::string& dds_topic) {
  if (starts_with(dds_topic, "rt/")) return dds_topic.substr(2);
  return {};
}

std::string service_request_topic(const std::string& ros_service) {
  return "rq" + ros_service + "Request";
}

std::string service_reply_topic(const std::string& ros_service) {
  return "rr" + ros_service + "Reply";
}

}  // namespace duo::services
