# The mission library (docs/operations.md), DDS-free: the rules of a mission without DDS or
# processes (the preflight, what ends a running mission, new plan ids, the tracking error as
# the robots published it, report.json and its plots), and its recordings: the MCAP writer and
# the ROS 2 message definitions (ros2msg) of every type in ../idl, generated from the IDL at
# build time by tools/idl_to_ros2msg.cpp. `duo mission` and `duo demo` use it through the thin
# DDS adapter in cli/src/mission/.

add_executable(duo-idl-to-ros2msg tools/idl_to_ros2msg.cpp)
file(GLOB_RECURSE mission_idl_files CONFIGURE_DEPENDS ${DUO_SOURCE_DIR}/idl/*.idl)
list(SORT mission_idl_files)
set(ros2msg_table ${CMAKE_CURRENT_BINARY_DIR}/generated/ros2msg_table.cpp)
add_custom_command(
  OUTPUT ${ros2msg_table}
  COMMAND duo-idl-to-ros2msg ${DUO_SOURCE_DIR}/idl ${ros2msg_table} ${mission_idl_files}
  DEPENDS duo-idl-to-ros2msg ${mission_idl_files}
  COMMENT "ROS 2 message definitions from idl/"
  VERBATIM)

file(GLOB duo_mission_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_mission STATIC ${duo_mission_sources} ${ros2msg_table})
target_include_directories(duo_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# duo_hardware_bridge and duo_controller for the state enums of bridge_status and
# controller_status only (bridge_state.hpp, agent_state.hpp).
target_link_libraries(duo_mission PUBLIC duo_common duo_core duo_hardware_bridge duo_controller
                                  PRIVATE duo_core_io nlohmann_json::nlohmann_json)
add_library(tetherduo::mission ALIAS duo_mission)
duo_dds_free(duo_mission)
