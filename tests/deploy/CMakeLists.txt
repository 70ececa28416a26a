# The systemd units of deploy/systemd (docs/deploy.md): systemd-analyze verify and security on
# each, the promises the docs make of them, and their command lines against the programs.
set(duo_unit_programs)
foreach(program duo-bridge duo-controller duo-localizer duo-planner)
  if(TARGET ${program})
    list(APPEND duo_unit_programs ${program})
  endif()
endforeach()
string(REPLACE ";" "," duo_unit_programs_define "${duo_unit_programs}")

duo_add_test(NAME deploy_units_test
             SOURCES test_units.cpp test_unit_promises.cpp test_unit_command_lines.cpp
                     unit_file.cpp scratch_root.cpp
             LIBS duo_test_support LABELS deploy)
target_compile_definitions(deploy_units_test PRIVATE
                           DUO_BUILT_PROGRAMS="${duo_unit_programs_define}")
if(duo_unit_programs)
  add_dependencies(deploy_units_test ${duo_unit_programs})
endif()

# The tests are listed from the unit files at build time (one verify test per file): a unit
# added, removed or renamed re-runs the glob, rebuilds the test and lists it again.
file(GLOB duo_unit_files CONFIGURE_DEPENDS ${DUO_SOURCE_DIR}/deploy/systemd/*)
set_source_files_properties(test_units.cpp PROPERTIES OBJECT_DEPENDS "${duo_unit_files}")
