# Where each file goes on a Pi or a laptop, by Debian package (the CPack components of
# cmake/Packaging.cmake): `shared` -> tetherduo, `robot` -> tetherduo-robot, `planner` ->
# tetherduo-planner, `tools` -> tetherduo-tools. The units and the udev rules name /usr/bin and
# /etc/duo, so the prefix is /usr unless one is given, and the system paths (/etc, /lib) are
# absolute: install into a scratch root with `DESTDIR=/tmp/root cmake --install build`.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix (the units expect /usr)" FORCE)
endif()
include(GNUInstallDirs)

set(duo_etc /etc/duo)
set(duo_units /lib/systemd/system)
set(duo_udev /lib/udev/rules.d)
set(duo_doc ${CMAKE_INSTALL_DATADIR}/doc)
set(duo_deploy ${CMAKE_CURRENT_SOURCE_DIR}/deploy)

# duo_install_program(target component): a program to /usr/bin.
function(duo_install_program target component)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${component})
endfunction()

# The Debian changelog, compressed as Debian wants it (deploy/debian/changelog is its source).
set(duo_changelog ${CMAKE_BINARY_DIR}/debian/changelog.Debian.gz)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/debian)
file(COPY_FILE ${duo_deploy}/debian/changelog ${CMAKE_BINARY_DIR}/debian/changelog.Debian)
# gzip -n: no name or time stamp in the header, so the package is the same at every build.
execute_process(COMMAND gzip -9nf ${CMAKE_BINARY_DIR}/debian/changelog.Debian
                RESULT_VARIABLE duo_gzip_result)
if(NOT duo_gzip_result EQUAL 0)
  message(FATAL_ERROR "could not compress the Debian changelog with gzip (${duo_gzip_result})")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${duo_deploy}/debian/changelog)

# duo_install_copyright(component package): the copyright file and the changelog every Debian
# package carries.
function(duo_install_copyright component package)
  install(FILES ${duo_deploy}/debian/copyright ${duo_changelog} DESTINATION ${duo_doc}/${package}
          COMPONENT ${component})
endfunction()

# --- tetherduo: what every machine of a duo shares -------------------------------------------
install(FILES ${duo_deploy}/config/robot.yaml DESTINATION ${duo_etc} COMPONENT shared)
install(FILES ${duo_deploy}/environment.example DESTINATION ${duo_etc} RENAME environment
        COMPONENT shared)
file(GLOB duo_dds_profiles CONFIGURE_DEPENDS ${duo_deploy}/dds/*.xml)
install(FILES ${duo_dds_profiles} DESTINATION ${duo_etc}/dds COMPONENT shared)
# lib/, not CMAKE_INSTALL_LIBDIR: with the /usr prefix that is the multiarch lib/x86_64-linux-gnu,
# and sysctl reads /usr/lib/sysctl.d only.
install(FILES ${duo_deploy}/sysctl/90-tetherduo.conf DESTINATION lib/sysctl.d COMPONENT shared)
file(GLOB duo_docs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/docs/*.md)
install(FILES ${duo_docs} ${CMAKE_CURRENT_SOURCE_DIR}/README.md ${duo_deploy}/README.md
        DESTINATION ${duo_doc}/tetherduo COMPONENT shared)
duo_install_copyright(shared tetherduo)

# --- tetherduo-robot: one robot's Pi ----------------------------------------------------------
foreach(program IN ITEMS duo-bridge duo-controller duo-localizer)
  duo_install_program(${program} robot)
endforeach()
install(FILES ${duo_deploy}/config/duo-bridge.yaml ${duo_deploy}/config/duo-controller.yaml
              ${duo_deploy}/config/duo-localizer.yaml
        DESTINATION ${duo_etc} COMPONENT robot)
file(GLOB duo_robot_units CONFIGURE_DEPENDS ${duo_deploy}/systemd/duo-bridge@*
     ${duo_deploy}/systemd/duo-controller@* ${duo_deploy}/systemd/duo-localizer@*
     ${duo_deploy}/systemd/duo-robot@*)
install(FILES ${duo_robot_units} DESTINATION ${duo_units} COMPONENT robot)
file(GLOB duo_udev_rules CONFIGURE_DEPENDS ${duo_deploy}/udev/*.rules)
install(FILES ${duo_udev_rules} DESTINATION ${duo_udev} COMPONENT robot)
duo_install_copyright(robot tetherduo-robot)

if(DUO_ROBOT_ONLY)
  return()
endif()

# duo_install_kkt_solver(program component package): the planner's linear solver
# (planner_service/kkt: libpardiso.so, the name Ipopt loads) in the package's private folder,
# /usr/lib/<package>/, where the program's RUNPATH points. Each package that plans carries
# its own copy, so that each installs alone.
function(duo_install_kkt_solver program component package)
  install(TARGETS duo_kkt_pardiso LIBRARY DESTINATION ${CMAKE_INSTALL_PREFIX}/lib/${package}
          COMPONENT ${component} NAMELINK_SKIP)
  set_target_properties(${program} PROPERTIES INSTALL_RPATH "\$ORIGIN/../lib/${package}")
endfunction()

# --- tetherduo-planner: the planning host -----------------------------------------------------
duo_install_program(duo-planner planner)
duo_install_kkt_solver(duo-planner planner tetherduo-planner)
install(FILES ${duo_deploy}/config/duo-planner.yaml DESTINATION ${duo_etc} COMPONENT planner)
file(GLOB duo_planner_units CONFIGURE_DEPENDS ${duo_deploy}/systemd/duo-planner*
     ${duo_deploy}/systemd/duo-discovery*)
install(FILES ${duo_planner_units} DESTINATION ${duo_units} COMPONENT planner)
duo_install_copyright(planner tetherduo-planner)

# --- tetherduo-tools: the operator's laptop ---------------------------------------------------
# duo, and duo-sim with the shipped scenarios for `duo demo` (which also runs the planner and
# the robots' programs: it needs tetherduo-planner and tetherduo-robot beside it).
duo_install_program(duo tools)
duo_install_kkt_solver(duo tools tetherduo-tools)
duo_install_program(duo-sim tools)
install(FILES ${duo_deploy}/config/duo-sim.yaml DESTINATION ${duo_etc} COMPONENT tools)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tetherduo COMPONENT tools)
duo_install_copyright(tools tetherduo-tools)
