# The clang sub-build of the fuzzers (see ../CMakeLists.txt): the readers of tetherduo::core,
# compiled with the fuzzer's coverage and the address and undefined-behaviour sanitizers.
cmake_minimum_required(VERSION 3.25)
project(tetherduo_fuzzers LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT DUO_SOURCE_DIR)
  message(FATAL_ERROR "fuzzers: pass -DDUO_SOURCE_DIR=<the TetherDuo tree>")
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# core and the parts of the common library it uses: logging, the config library, the robot,
# the input helpers (duo/common/input.hpp).
file(GLOB core_sources CONFIGURE_DEPENDS ${DUO_SOURCE_DIR}/core/src/*.cpp
     ${DUO_SOURCE_DIR}/common/src/config/*.cpp)
list(FILTER core_sources EXCLUDE REGEX "map_image_no_png[.]cpp$")  # the fuzzers read PNG maps
add_library(fuzz_core STATIC ${core_sources} ${DUO_SOURCE_DIR}/common/src/log.cpp
                             ${DUO_SOURCE_DIR}/common/src/robot_description.cpp
                             ${DUO_SOURCE_DIR}/common/src/input.cpp)
target_include_directories(fuzz_core PUBLIC ${DUO_SOURCE_DIR}/core/include
                                            ${DUO_SOURCE_DIR}/common/include)
target_compile_options(fuzz_core PUBLIC ${sanitize} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_core PUBLIC ${sanitize})
target_link_libraries(fuzz_core PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog
                               PRIVATE nlohmann_json::nlohmann_json PNG::PNG PkgConfig::CAIRO)

foreach(name IN ITEMS scenario plan map_image)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_core nlohmann_json::nlohmann_json)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE DUO_SOURCE_DIR="${DUO_SOURCE_DIR}")
endforeach()

# The LDS-01 decoder: DDS-free and dependency-free (its header and revolution.hpp).
add_executable(fuzz_lds01 ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_lds01.cpp
                          ${DUO_SOURCE_DIR}/localizer/src/lds01_protocol.cpp)
target_include_directories(fuzz_lds01 PRIVATE ${DUO_SOURCE_DIR}/localizer/include)
target_compile_options(fuzz_lds01 PRIVATE ${sanitize} -fsanitize=fuzzer)
target_link_options(fuzz_lds01 PRIVATE ${sanitize} -fsanitize=fuzzer)
