# Helpers every test may link: domain leases, child processes, waiting with a deadline, the
# robots' programs on the simulator (sim_stack.hpp).
add_library(duo_test_support src/process.cpp src/sim_stack.cpp)
target_include_directories(duo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(duo_test_support PRIVATE DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                   DUO_SOURCE_DIR="${DUO_SOURCE_DIR}")
target_link_libraries(duo_test_support PUBLIC duo_common Threads::Threads)
