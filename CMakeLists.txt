cmake_minimum_required(VERSION 3.25)
project(tetherduo VERSION 0.1.0 DESCRIPTION "Planning and control for a tethered robot duo"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every program lands in build/bin, every library in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(DUO_BUILD_TESTS "Build the test suite" ON)
option(DUO_BUILD_BENCH "Build the benchmarks" ON)
option(DUO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(DuoTargets)

# Our own code is warning-free. Generated and third-party code is compiled or
# included as system code (see idl/CMakeLists.txt and the imported targets).
add_compile_options(-Wall -Wextra -Werror)

set(DUO_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(DUO_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared CACHE PATH
    "The shared contracts folder (specs, scenarios, golden vectors)")

if(DUO_BUILD_TESTS)
  if(NOT EXISTS ${DUO_SHARED_DIR}/spec/plan.md)
    message(FATAL_ERROR
      "The tests read the shared contracts (golden vectors, scenarios) from DUO_SHARED_DIR="
      "'${DUO_SHARED_DIR}', which has no spec/plan.md. Put the shared/ folder beside this "
      "checkout, pass -DDUO_SHARED_DIR=/path/to/shared, or configure with -DDUO_BUILD_TESTS=OFF.")
  endif()
  enable_testing()
  include(GoogleTest)
endif()

# Components, bottom up. Each is a library with no DDS in it plus a thin program.
foreach(component IN ITEMS idl common services core hardware_bridge localizer controller_agent
                           planner_service sim mission cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

if(DUO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DUO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
