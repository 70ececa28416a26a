# libFuzzer targets on the scenario reader, the plan reader, the map image readers and the
# LDS-01 decoder.
# libFuzzer needs clang while the main build uses g++, so they are a separate clang build of
# their own small project (project/), run as an ExternalProject; each fuzzer's bounded run is a
# CTest test. Without clang (or with DUO_BUILD_FUZZERS=OFF) there are none.
find_program(DUO_CLANG clang)
find_program(DUO_CLANGXX clang++)
if(NOT DUO_BUILD_FUZZERS)
  return()
endif()
if(NOT DUO_CLANG OR NOT DUO_CLANGXX)
  message(STATUS "fuzzers: clang not found, skipping (install the Debian package 'clang')")
  return()
endif()

include(ExternalProject)
set(duo_fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/build)
ExternalProject_Add(duo_fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/project
  BINARY_DIR ${duo_fuzz_bin}
  CMAKE_ARGS -DCMAKE_C_COMPILER=${DUO_CLANG} -DCMAKE_CXX_COMPILER=${DUO_CLANGXX}
             -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDUO_SOURCE_DIR=${DUO_SOURCE_DIR}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON        # the sources live outside the sub-project: let its own build decide
  USES_TERMINAL_BUILD ON)

# A bounded run each: ~25 s, new inputs into a scratch corpus in the build tree, the seeds
# read from the source tree, with a fixed random seed so a CI run is reproducible (fuzz longer
# by hand, without -seed, to explore). Any crash, leak, uncaught exception or slow input fails
# the test.
set(duo_fuzz_seconds 25 CACHE STRING "Seconds each fuzzer runs under ctest")
# duo_fuzz_test(name [COMPONENT c] seed-dirs...): the test c_fuzz_<name> (c: core unless said).
function(duo_fuzz_test name)
  cmake_parse_arguments(ARG "" "COMPONENT" "" ${ARGN})
  if(NOT ARG_COMPONENT)
    set(ARG_COMPONENT core)
  endif()
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME ${ARG_COMPONENT}_fuzz_${name}
           COMMAND ${duo_fuzz_bin}/fuzz_${name} -max_total_time=${duo_fuzz_seconds} -timeout=10
                   -seed=1
                   -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
                   -artifact_prefix=${scratch}/ ${scratch} ${ARG_UNPARSED_ARGUMENTS})
  set_tests_properties(${ARG_COMPONENT}_fuzz_${name} PROPERTIES LABELS "${ARG_COMPONENT};fuzz"
                       TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
endfunction()

duo_fuzz_test(scenario ${DUO_SOURCE_DIR}/scenarios ${DUO_SHARED_DIR}/scenarios/bad)
duo_fuzz_test(plan ${CMAKE_CURRENT_SOURCE_DIR}/corpus/plan)
duo_fuzz_test(map_image ${CMAKE_CURRENT_SOURCE_DIR}/corpus/map_image ${DUO_SOURCE_DIR}/scenarios/maps)
duo_fuzz_test(lds01 COMPONENT localizer ${CMAKE_CURRENT_SOURCE_DIR}/corpus/lds01)
