# tetherduo::common: logging, config, the program skeleton, rate loops, systemd, domain locks.
# No DDS: the DDS-free component libraries link it (and only it) for these.

add_library(duo_common
  src/log.cpp
  src/config/error.cpp
  src/config/node.cpp
  src/config/rule.cpp
  src/config/print.cpp
  src/robot_description.cpp
  src/app.cpp
  src/dds_profile.cpp
  src/dds_security.cpp
  src/machine_environment.cpp
  src/input.cpp
  src/rate_loop.cpp
  src/domain_lock.cpp
  src/stop_latch.cpp
  src/pty.cpp)
target_include_directories(duo_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Eigen (headers only) for config/eigen.hpp, the Eigen vector fields of the components' configs.
target_link_libraries(duo_common PUBLIC spdlog::spdlog yaml-cpp CLI11::CLI11 Threads::Threads
                                        Eigen3::Eigen
                                 PRIVATE PkgConfig::SYSTEMD util)
target_compile_definitions(duo_common PRIVATE DUO_VERSION="${PROJECT_VERSION}")
add_library(tetherduo::common ALIAS duo_common)
duo_dds_free(duo_common)
