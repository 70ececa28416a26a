# Speed of scan matching on the known map. Run: build/bin/bench_localizer
add_executable(bench_localizer bench_localizer.cpp)
target_link_libraries(bench_localizer PRIVATE duo_localizer benchmark::benchmark)
# The synthetic revolutions of the matcher's tests.
target_include_directories(bench_localizer PRIVATE ${DUO_SOURCE_DIR}/tests/localizer)
target_compile_definitions(bench_localizer PRIVATE DUO_SOURCE_DIR="${DUO_SOURCE_DIR}"
                                                   DUO_SHARED_DIR="${DUO_SHARED_DIR}")
