# Helpers every test may link: domain leases, child processes, waiting with a deadline,
# the duo on the simulator as separate processes (duo_on_sim.hpp).
add_library(duo_test_support src/process.cpp src/duo_on_sim.cpp)
target_include_directories(duo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(duo_test_support PRIVATE DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
target_link_libraries(duo_test_support PUBLIC duo_common Threads::Threads)
