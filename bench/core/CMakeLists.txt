# Speed of the core queries the planner leans on. Run: build/bin/bench_core
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE duo_core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE DUO_SOURCE_DIR="${DUO_SOURCE_DIR}")
