# ROS 2's discovery (ros_discovery_info) between us and a ROS 2 participant played by Cyclone DDS
# (cyclone_ros2.c): ROS 2 itself cannot be installed here. Cyclone DDS (Debian's cyclonedds-dev,
# and cyclonedds-tools for idlc) is in scripts/install-deps; without it the test skips.
find_package(CycloneDDS QUIET)
set(have_cyclone 0)
if(CycloneDDS_FOUND AND TARGET CycloneDDS::ddsc)
  find_program(DUO_IDLC idlc)
endif()
if(CycloneDDS_FOUND AND TARGET CycloneDDS::ddsc AND DUO_IDLC)
  set(have_cyclone 1)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(
    OUTPUT ${gen}/ros2_types.c ${gen}/ros2_types.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${DUO_IDLC} -x final -o ${gen}
            ${CMAKE_CURRENT_SOURCE_DIR}/ros2_types.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2_types.idl
    COMMENT "idlc ros2_types.idl"
    VERBATIM)
  add_executable(cyclone_ros2 cyclone_ros2.c ${gen}/ros2_types.c)
  # Generated code is not ours: no warnings from it (idl/CMakeLists.txt does the same).
  set_source_files_properties(${gen}/ros2_types.c PROPERTIES COMPILE_OPTIONS -w)
  target_include_directories(cyclone_ros2 SYSTEM PRIVATE ${gen})
  target_link_libraries(cyclone_ros2 PRIVATE CycloneDDS::ddsc)
  set_target_properties(cyclone_ros2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
else()
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found: the ROS 2 "
                 "interoperability tests will skip")
endif()

duo_add_test(NAME ros2_interop_test SOURCES test_ros2_interop.cpp
             LIBS duo_services duo_test_support LABELS cli)
target_compile_definitions(ros2_interop_test PRIVATE DUO_HAVE_CYCLONE=${have_cyclone})
add_dependencies(ros2_interop_test duo duo-example-talker)
if(have_cyclone)
  add_dependencies(ros2_interop_test cyclone_ros2)
endif()
