# The Debian packages, one per role (docs/deploy.md): `cmake --build build --target package`
# writes them into the build folder. Components (cmake/Install.cmake) -> packages:
#   shared  -> tetherduo          what every machine shares: robot.yaml, the machine's
#                                 environment, the DDS profiles, the sysctl, the docs
#   robot   -> tetherduo-robot    bridge, controller, localiser, their units and configs, udev
#   planner -> tetherduo-planner  the planning service, its unit, the discovery server's unit
#   tools   -> tetherduo-tools    duo and duo-sim, the scenarios
# A robot-only build (DUO_ROBOT_ONLY) makes the first two.
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_NAME tetherduo)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# Each package's Description is its own summary line and text (duo_package below); CPack would
# put the project's summary above it.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "")
set(CPACK_PACKAGE_CONTACT "TetherDuo developers <tetherduo@tetherduo.org>")
set(CPACK_PACKAGE_VENDOR "TetherDuo")
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # name_version-release_arch.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)   # Depends from dpkg-shlibdeps, for this architecture
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_STRIP_FILES ON)                # the debug info stays in the build tree
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/packages)

# The architecture is the target's: dpkg's own when building natively, the cross target's
# otherwise (scripts/cross-build-arm64).
if(CMAKE_CROSSCOMPILING)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^armv7")
    set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE armhf)
  else()
    message(FATAL_ERROR "packaging: no Debian architecture known for ${CMAKE_SYSTEM_PROCESSOR}")
  endif()
endif()

set(duo_version "${PROJECT_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}")
set(duo_debian ${CMAKE_CURRENT_SOURCE_DIR}/deploy/debian)

# duo_package(component package summary description conffiles... [DEPENDS d] [SCRIPTS])
function(duo_package component package summary description)
  cmake_parse_arguments(ARG "SCRIPTS" "DEPENDS" "CONFFILES" ${ARGN})
  string(TOUPPER ${component} upper)
  set(CPACK_DEBIAN_${upper}_PACKAGE_NAME ${package} PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_FILE_NAME DEB-DEFAULT PARENT_SCOPE)
  set(CPACK_COMPONENT_${upper}_DISPLAY_NAME ${package} PARENT_SCOPE)
  # Debian's Description: the summary line, then the long text.
  set(CPACK_DEBIAN_${upper}_DESCRIPTION "${summary}\n${description}" PARENT_SCOPE)
  if(ARG_DEPENDS)
    set(CPACK_DEBIAN_${upper}_PACKAGE_DEPENDS "${ARG_DEPENDS}" PARENT_SCOPE)
  endif()
  # conffiles: dpkg keeps an admin's edits of these across upgrades and asks before replacing.
  set(control_dir ${CMAKE_BINARY_DIR}/debian/${package})
  file(MAKE_DIRECTORY ${control_dir})
  list(JOIN ARG_CONFFILES "\n" conffiles)
  file(WRITE ${control_dir}/conffiles "${conffiles}\n")
  set(extra ${control_dir}/conffiles)
  if(ARG_SCRIPTS)
    foreach(script IN ITEMS postinst prerm postrm)
      if(EXISTS ${duo_debian}/${package}.${script})
        configure_file(${duo_debian}/${package}.${script} ${control_dir}/${script} COPYONLY)
        list(APPEND extra ${control_dir}/${script})
      endif()
    endforeach()
  endif()
  set(CPACK_DEBIAN_${upper}_PACKAGE_CONTROL_EXTRA "${extra}" PARENT_SCOPE)
endfunction()

set(duo_dds_conffiles)
foreach(profile IN LISTS duo_dds_profiles)  # from cmake/Install.cmake
  get_filename_component(name ${profile} NAME)
  list(APPEND duo_dds_conffiles /etc/duo/dds/${name})
endforeach()

duo_package(shared tetherduo
  "tethered robot duo: shared configuration and documentation"
  "The robot description, the machine's environment (domain id, DDS profile),\nthe Fast DDS profiles (multicast LAN, Discovery Server), the socket buffer\nsysctl and the docs that every machine of a duo shares."
  CONFFILES /etc/duo/robot.yaml /etc/duo/environment ${duo_dds_conffiles} SCRIPTS)
set(CPACK_DEBIAN_SHARED_PACKAGE_ARCHITECTURE all)  # text only: one package for every machine
duo_package(robot tetherduo-robot
  "tethered robot duo: the programs of one robot's Raspberry Pi"
  "The Dynamixel hardware bridge, the MRAC controller agent and the LDS-01\nlocaliser, their systemd units (duo-robot@left.target) and udev rules.\nEnables nothing by itself."
  DEPENDS "tetherduo (= ${duo_version}), adduser"
  CONFFILES /etc/duo/duo-bridge.yaml /etc/duo/duo-controller.yaml /etc/duo/duo-localizer.yaml
  SCRIPTS)
if(NOT DUO_ROBOT_ONLY)
  duo_package(planner tetherduo-planner
    "tethered robot duo: the planning service"
    "Plans the duo's gathering trajectories (Ipopt) on /duo/plan, and runs the\nFast DDS Discovery Server for Wi-Fi. Enables nothing by itself."
    DEPENDS "tetherduo (= ${duo_version}), adduser, fastdds-tools"
    CONFFILES /etc/duo/duo-planner.yaml SCRIPTS)
  duo_package(tools tetherduo-tools
    "tethered robot duo: the operator's duo command"
    "duo plans, checks and plots tasks, runs and stops missions on the robots,\nrecords topics, and with the simulator (duo-sim) and the other packages\nruns the simulated mission, duo demo."
    DEPENDS "tetherduo (= ${duo_version})"
    CONFFILES /etc/duo/duo-sim.yaml)
  set(CPACK_COMPONENTS_ALL shared robot planner tools)
else()
  set(CPACK_COMPONENTS_ALL shared robot)
endif()

include(CPack)
