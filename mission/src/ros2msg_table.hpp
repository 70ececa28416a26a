#pragma once
// The generated table's declaration (its definition is generated: ros2msg_table.cpp).
#include "duo/mission/ros2msg.hpp"

namespace duo::mission::detail {
const std::vector<MessageDefinition>& definitions();
}  // namespace duo::mission::detail
