# The mission's rules without DDS (mission/, docs/operations.md): the preflight, what ends a
# running mission, plan ids, the tracking error from published poses, report.json, the plots.
duo_add_test(NAME mission_unit_test
             SOURCES test_rules.cpp test_phase.cpp test_report.cpp test_preflight.cpp
                     test_fault_watch.cpp test_tracking.cpp test_mcap_writer.cpp test_ros2msg.cpp
                     test_pacing.cpp test_estimate_plot.cpp
             LIBS duo_mission nlohmann_json::nlohmann_json duo_test_support LABELS mission)
duo_add_test(NAME mission_program_test SOURCES test_mission_program.cpp
             LIBS duo_services nlohmann_json::nlohmann_json duo_test_support LABELS mission TIMEOUT 300 SERIAL)
add_dependencies(mission_program_test duo duo-sim duo-bridge duo-controller)
