# The mission library (docs/operations.md): the rules of a mission without DDS or processes:
# the preflight, what ends a running mission, new plan ids, the tracking error as the robots
# published it, report.json and its plots. `duo mission` and `duo demo` use it through the
# thin DDS adapter in cli/src/mission/.
file(GLOB duo_mission_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_mission STATIC ${duo_mission_sources})
target_include_directories(duo_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# duo_hardware_bridge and duo_controller for the state enums of bridge_status and
# controller_status only (bridge_state.hpp, agent_state.hpp).
target_link_libraries(duo_mission PUBLIC duo_common duo_core duo_hardware_bridge duo_controller
                                  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
add_library(tetherduo::mission ALIAS duo_mission)
