# bench_plan: plans lab-8 (N = 200, fixed net and auto) and paper-sim, printing time per
# stage, Ipopt iterations and peak RSS (docs/performance.md).
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE duo_planner duo_core duo_core_io duo_common)
target_compile_definitions(bench_plan PRIVATE DUO_SHARED_DIR="${DUO_SHARED_DIR}")
