# Tests of `duo demo` (cli/src/demo/, docs/demo.md): its parts without DDS, then the whole job
# as a real process on open-3 (about 40 s) and lab-8, both controllers on open-3 (--compare),
# a bad scenario, and an interrupt mid-mission.
duo_add_test(NAME demo_unit_test
             SOURCES test_trace_analysis.cpp test_report.cpp test_sim_output.cpp test_child_process.cpp
                     test_run_summary.cpp
             LIBS duo_demo nlohmann_json::nlohmann_json duo_test_support LABELS demo)
duo_add_test(NAME demo_program_test SOURCES test_demo_program.cpp
             LIBS duo_services duo_test_support nlohmann_json::nlohmann_json LABELS demo TIMEOUT 150
             SERIAL)
add_dependencies(demo_program_test duo duo-sim duo-bridge duo-controller duo-planner)
