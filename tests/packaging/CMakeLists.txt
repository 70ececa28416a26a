# The packages for the Pis and the laptop (cmake/Packaging.cmake) and the robot-only build
# (docs/deploy.md). Slow, so the suite starts them first; each uses one core, niced.
duo_add_test(NAME packaging_test SOURCES test_packages.cpp LIBS duo_test_support
             LABELS packaging TIMEOUT 1200)
target_compile_definitions(packaging_test PRIVATE DUO_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                                  DUO_PACKAGE_VERSION="${duo_version}")
# cpack installs every program: they must be built first.
add_dependencies(packaging_test duo duo-sim duo-planner duo-bridge duo-controller duo-localizer)

duo_add_test(NAME packaging_robot_only_test SOURCES test_robot_only_build.cpp
             LIBS duo_test_support LABELS packaging TIMEOUT 1800)
target_compile_definitions(packaging_robot_only_test PRIVATE DUO_PACKAGE_VERSION="${duo_version}")
