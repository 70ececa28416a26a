# duo, the operator's tool: one file per subcommand, over the component libraries.
file(GLOB duo_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(duo ${duo_cli_sources})
target_link_libraries(duo PRIVATE duo_common duo_core duo_planner duo_planner_service)
