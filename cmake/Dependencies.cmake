# Finds every third-party dependency. Each failure names the Debian package
# that provides it; scripts/install-deps installs them all.

macro(duo_require_package name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "TetherDuo needs ${name}: install the Debian package '${debian_package}' "
      "(or run: sudo scripts/install-deps)")
  endif()
endmacro()

# What the robots' programs need (DUO_ROBOT_ONLY builds from these alone) ...
duo_require_package(fastcdr libfastcdr-dev)
duo_require_package(fastrtps libfastrtps-dev)
duo_require_package(Eigen3 libeigen3-dev NO_MODULE)
duo_require_package(spdlog libspdlog-dev)
duo_require_package(yaml-cpp libyaml-cpp-dev)
duo_require_package(CLI11 libcli11-dev)
duo_require_package(Threads build-essential)

# ... and what the planner, the simulator, the operator's tool and the tests add.
if(NOT DUO_ROBOT_ONLY)
  duo_require_package(nlohmann_json nlohmann-json3-dev)
  duo_require_package(GTest "googletest libgtest-dev libgmock-dev")
  duo_require_package(benchmark libbenchmark-dev)
  duo_require_package(box2d libbox2d-dev)
  duo_require_package(PNG libpng-dev)
else()
  # PNG map images (spec/scenario.md) when libpng is there; without it the robot programs read
  # PGM maps and refuse a PNG one by name (core/src/map_image.cpp).
  find_package(PNG QUIET)
endif()

find_program(FASTDDSGEN fastddsgen)
if(NOT FASTDDSGEN)
  message(FATAL_ERROR "TetherDuo needs fastddsgen: install the Debian package 'fastddsgen'")
endif()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "TetherDuo needs pkg-config: install the Debian package 'pkg-config'")
endif()

macro(duo_require_pkgconfig prefix module debian_package)
  pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
  if(NOT ${prefix}_FOUND)
    message(FATAL_ERROR
      "TetherDuo needs ${module} (pkg-config): install the Debian package '${debian_package}'")
  endif()
endmacro()

duo_require_pkgconfig(SYSTEMD libsystemd libsystemd-dev)
if(NOT DUO_ROBOT_ONLY)
  duo_require_pkgconfig(IPOPT ipopt coinor-libipopt-dev)
  duo_require_pkgconfig(CAIRO cairo libcairo2-dev)
endif()
