# The planning service: the request codec and worker pool (tetherduo::planner_service) and the
# duo-planner program that wires them to /duo/plan.
add_library(duo_planner_service src/request_codec.cpp src/planning_pool.cpp
                                src/service_config.cpp src/remote_client.cpp src/error_code.cpp)
target_include_directories(duo_planner_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_planner_service PUBLIC duo_planner duo_core duo_core_io duo_services)
add_library(tetherduo::planner_service ALIAS duo_planner_service)

add_executable(duo-planner main.cpp)
target_link_libraries(duo-planner PRIVATE duo_planner_service)
