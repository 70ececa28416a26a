#include "duo/mission/ros2msg.hpp"

#include "ros2msg_table.hpp"

namespace duo::mission {

const std::vector<MessageDefinition>& all_message_definitions() { return detail::definitions(); }

const MessageDefinition* find_message_definition(std::string_view name) {
  for (const auto& d : detail::definitions()) {
    if (d.dds_name == name || d.ros_name == name) return &d;
  }
  return nullptr;
}

std::string ros_type_name(std::string_view dds_name) {
  // pkg::msg::dds_::Type_ -> pkg/msg/Type
  const std::string_view marker = "::dds_::";
  const auto at = dds_name.find(marker);
  if (at == std::string_view::npos || !dds_name.ends_with("_")) return std::string(dds_name);
  std::string ns(dds_name.substr(0, at));
  for (std::size_t p = ns.find("::"); p != std::string::npos; p = ns.find("::")) {
    ns.replace(p, 2, "/");
  }
  const auto type = dds_name.substr(at + marker.size());
  return ns + "/" + std::string(type.substr(0, type.size() - 1));
}

}  // namespace duo::mission
