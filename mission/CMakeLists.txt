# tetherduo::mission: the mission client's DDS-free core. So far: the MCAP writer of the
# recordings and the ROS 2 message definitions (ros2msg) of every type in ../idl, generated
# from the IDL at build time by tools/idl_to_ros2msg.cpp.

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

add_library(duo_mission
  src/mcap_writer.cpp
  src/ros2msg.cpp
  ${ros2msg_table})
target_include_directories(duo_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_mission PUBLIC duo_common)
add_library(tetherduo::mission ALIAS duo_mission)
duo_dds_free(duo_mission)
