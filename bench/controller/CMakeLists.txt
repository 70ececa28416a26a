# duo-bench-controller: controller step times, and duo-controller's CPU, RSS and pose->torque
# latency over loopback DDS next to a plain DDS ping-pong. Prints tables (docs/performance.md).
if(TARGET duo_services AND TARGET duo-controller)
  add_executable(duo-bench-controller bench_controller.cpp)
  target_link_libraries(duo-bench-controller PRIVATE duo_controller duo_services duo_security
                                                     duo_test_support)
  target_include_directories(duo-bench-controller PRIVATE ${DUO_SOURCE_DIR}/tests/controller_agent)
  target_compile_definitions(duo-bench-controller PRIVATE DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(duo-bench-controller duo-controller)
endif()
