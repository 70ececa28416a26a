# bench_bridge: duo-bridge against the emulated servos (see docs/performance.md).
if(TARGET duo-bridge)
  add_executable(bench_bridge bench_bridge.cpp)
  target_link_libraries(bench_bridge PRIVATE duo_dynamixel_emulation duo_services
                                             duo_test_support CLI11::CLI11)
  target_compile_definitions(bench_bridge PRIVATE DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(bench_bridge duo-bridge)
endif()
