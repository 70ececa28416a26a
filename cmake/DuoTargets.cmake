# Small helpers so every component's CMakeLists reads the same way.

# duo_add_test(NAME name SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l] [TIMEOUT s] [SERIAL]
#              [FIXTURES f])
# One GoogleTest executable; each TEST is discovered as its own CTest test. SERIAL: its tests
# run alone (ctest -j runs nothing beside them), for tests of many real-time processes whose
# deadlines (100 ms stale-pose limits) a loaded 2-core machine would miss. FIXTURES: the CTest
# fixtures its tests need (a test that FIXTURES_SETUP f runs first, once, for all of them).
function(duo_add_test)
  cmake_parse_arguments(ARG "SERIAL" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;FIXTURES" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${ARG_NAME} PRIVATE
    DUO_SOURCE_DIR="${DUO_SOURCE_DIR}" DUO_SHARED_DIR="${DUO_SHARED_DIR}"
    DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin" DUO_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/tests")
  set(serial)
  if(ARG_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  set(fixtures)
  if(ARG_FIXTURES)
    set(fixtures FIXTURES_REQUIRED "${ARG_FIXTURES}")
  endif()
  gtest_discover_tests(${ARG_NAME}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" ${serial} ${fixtures})
endfunction()

# duo_dds_free(target): the DDS-free libraries stay DDS-free (enforced; see the file).
include(${CMAKE_CURRENT_LIST_DIR}/DdsFree.cmake)
