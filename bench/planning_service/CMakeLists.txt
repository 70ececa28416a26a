add_executable(bench-remote-plan remote_overhead.cpp)
target_link_libraries(bench-remote-plan PRIVATE duo_planner_service tetherduo::msgs_typesupport)
target_compile_definitions(bench-remote-plan PRIVATE DUO_SOURCE_DIR="${DUO_SOURCE_DIR}"
                                                     DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench-remote-plan duo-planner)
