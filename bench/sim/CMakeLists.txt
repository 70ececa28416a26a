# The simulator's real-time factor (docs/performance.md, "Simulator").
add_executable(bench_sim_realtime bench_sim_realtime.cpp)
target_link_libraries(bench_sim_realtime PRIVATE duo_sim duo_core spdlog::spdlog)
target_compile_definitions(bench_sim_realtime PRIVATE DUO_SOURCE_DIR="${DUO_SOURCE_DIR}")
