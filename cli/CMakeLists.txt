# duo, the operator's tool: one file per subcommand, over the component libraries.
# The mission client's DDS side (cli/src/mission/: the monitor, the runner over the DDS-free
# duo_mission) and `duo demo`'s parts (cli/src/demo/, docs/demo.md) are libraries of their
# own so that tests can use them without running the whole job.
# The topic recorder (cli/src/record/): `duo record`'s and `duo mission run`'s recordings.
file(GLOB duo_record_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/record/*.cpp)
add_library(duo_record STATIC ${duo_record_sources})
target_include_directories(duo_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_record PUBLIC duo_mission duo_services)

# The graph commands' DDS-free half (cli/src/graph/: names, QoS compatibility, ros2cli's
# layout), a library so that its unit test needs no DDS participant.
file(GLOB duo_graph_view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/graph/*.cpp)
add_library(duo_graph_view STATIC ${duo_graph_view_sources})
target_include_directories(duo_graph_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_graph_view PUBLIC duo_services duo_common)

# Messages of any of our types by its discovered name (cli/message/: the schema table from
# the ROS 2 definitions of idl/, values, CDR and YAML), DDS-free: `duo topic echo` and `pub`.
# A folder of its own, outside src/ (whose headers include the middleware), so that the check
# of its include folder sees only its own headers.
file(GLOB duo_message_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/message/src/*.cpp)
add_library(duo_message STATIC ${duo_message_sources})
target_include_directories(duo_message PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/message/include)
target_link_libraries(duo_message PUBLIC duo_mission duo_common)
duo_dds_free(duo_message)

# `duo status`'s screen (cli/src/status/: latest sample per source, stale and missing, the
# lines), DDS-free so that its unit test drives it with made-up arrival times.
file(GLOB duo_status_board_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/status/*.cpp)
add_library(duo_status_board STATIC ${duo_status_board_sources})
target_include_directories(duo_status_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_status_board PUBLIC duo_mission duo_hardware_bridge)

file(GLOB duo_mission_client_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/mission/*.cpp)
add_library(duo_mission_client STATIC ${duo_mission_client_sources})
target_include_directories(duo_mission_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_mission_client PUBLIC duo_mission duo_record duo_common duo_core duo_services
                                         PRIVATE Threads::Threads)

file(GLOB duo_demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/demo/*.cpp)
add_library(duo_demo STATIC ${duo_demo_sources})
target_include_directories(duo_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# duo_planner for Eq. 10 on the driven paths (evaluate_plan_costs);
# duo_hardware_bridge and duo_controller for the state enums of bridge_status and
# controller_status only (bridge_state.hpp, agent_state.hpp): the demo parses them as they come.
target_link_libraries(duo_demo PUBLIC duo_mission_client duo_common duo_core duo_core_io duo_services duo_planner duo_planner_service
                               duo_hardware_bridge duo_controller
                               PRIVATE nlohmann_json::nlohmann_json Threads::Threads)


file(GLOB duo_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(duo ${duo_cli_sources})
target_link_libraries(duo PRIVATE duo_common duo_core duo_core_io duo_planner duo_planner_service duo_demo
                          duo_mission_client duo_record duo_graph_view duo_message
                          duo_status_board duo_security)
