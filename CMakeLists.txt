cmake_minimum_required(VERSION 3.25)
# Release at -O2, as Debian builds its packages: GCC 12 at CMake's default -O3 reports false
# -Wrestrict and -Warray-bounds inside libstdc++ (GCC bug 105329), which -Werror makes errors.
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of Release builds")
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

# A robot Pi needs only the bridge, the controller and the localiser: DUO_ROBOT_ONLY builds those
# (and their libraries) from Fast DDS, Eigen, spdlog, yaml-cpp, CLI11 and libsystemd alone, with
# no planner, simulator, operator's tool, tests or benchmarks (docs/deploy.md).
option(DUO_ROBOT_ONLY "Build only the robots' programs (bridge, controller, localiser)" OFF)
if(DUO_ROBOT_ONLY)
  set(duo_full_build OFF)
else()
  set(duo_full_build ON)
endif()
option(DUO_BUILD_TESTS "Build the test suite" ${duo_full_build})
option(DUO_BUILD_BENCH "Build the benchmarks" ${duo_full_build})
option(DUO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" ${duo_full_build})
if(DUO_ROBOT_ONLY AND (DUO_BUILD_TESTS OR DUO_BUILD_BENCH OR DUO_BUILD_FUZZERS))
  message(FATAL_ERROR "DUO_ROBOT_ONLY builds no tests, benchmarks or fuzzers (they need the "
                      "desktop libraries): leave DUO_BUILD_TESTS, DUO_BUILD_BENCH and "
                      "DUO_BUILD_FUZZERS off")
endif()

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
set(duo_components idl common security services core hardware_bridge localizer controller_agent)
if(NOT DUO_ROBOT_ONLY)
  list(APPEND duo_components planner_service sim mission cli)
endif()
foreach(component IN LISTS duo_components)
  add_subdirectory(${component})
endforeach()

# Where everything goes on a Pi or a laptop, and the Debian packages made of it (docs/deploy.md).
include(Install)
include(Packaging)

if(DUO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DUO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
