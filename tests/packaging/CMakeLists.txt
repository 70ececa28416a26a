# The packages for the Pis and the laptop (cmake/Packaging.cmake) and the robot-only build
# (docs/deploy.md). Slow, so the suite starts them first (tests/CMakeLists.txt); each uses one
# core, niced.

# The packages, made once from this build into a scratch folder for all the tests that read
# them (the fixture duo_packages). cpack installs every program: they are built first.
set(duo_test_packages ${CMAKE_BINARY_DIR}/tests/packages)
add_test(NAME packaging.MakePackages
         COMMAND bash -c "rm -rf \"$1\" && nice -n 10 \"$0\" --config \"$2\" -B \"$1\" -D CPACK_OUTPUT_FILE_PREFIX=\"$1\""
                 ${CMAKE_CPACK_COMMAND} ${duo_test_packages} ${CMAKE_BINARY_DIR}/CPackConfig.cmake)
set_tests_properties(packaging.MakePackages PROPERTIES FIXTURES_SETUP duo_packages TIMEOUT 900
                                                       LABELS packaging)

duo_add_test(NAME packaging_test SOURCES test_packages.cpp LIBS duo_test_support
             LABELS packaging TIMEOUT 600 FIXTURES duo_packages)
target_compile_definitions(packaging_test PRIVATE DUO_PACKAGES_DIR="${duo_test_packages}"
                                                  DUO_PACKAGE_VERSION="${duo_version}")
add_dependencies(packaging_test duo duo-sim duo-planner duo-bridge duo-controller duo-localizer)

duo_add_test(NAME packaging_robot_only_test SOURCES test_robot_only_build.cpp
             LIBS duo_test_support LABELS packaging TIMEOUT 1800)
target_compile_definitions(packaging_robot_only_test PRIVATE DUO_PACKAGE_VERSION="${duo_version}")
