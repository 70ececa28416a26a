# Tests of tetherduo::localizer: one executable per unit.
duo_add_test(NAME localizer_odometry_history_test SOURCES test_odometry_history.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_filter_test SOURCES test_pose_filter.cpp test_localization.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_scan_matcher_test SOURCES test_scan_matcher.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_scan_points_test SOURCES test_scan_points.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_coarse_search_test SOURCES test_coarse_search.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_lds01_protocol_test SOURCES test_lds01_protocol.cpp
             LIBS duo_localizer LABELS localizer)
duo_add_test(NAME localizer_lds01_driver_test SOURCES test_lds01_driver.cpp
             LIBS duo_localizer duo_lds_emulation duo_test_support LABELS localizer)
duo_add_test(NAME localizer_config_test SOURCES test_localizer_config.cpp
             LIBS duo_localizer LABELS localizer)
# The program (needs duo-localizer built).
duo_add_test(NAME localizer_program_test SOURCES test_duo_localizer.cpp
             LIBS duo_test_support LABELS localizer)
add_dependencies(localizer_program_test duo-localizer)
# The localisation path on the simulator: duo-sim's scanners, duo-bridge, duo-localizer.
duo_add_test(NAME localizer_on_sim_test SOURCES test_localizer_on_sim.cpp
             LIBS duo_services duo_test_support LABELS localizer integration SERIAL)
add_dependencies(localizer_on_sim_test duo-localizer duo-sim duo-bridge duo)
# The program's conversions, compiled from its own source.
duo_add_test(NAME localizer_messages_test
             SOURCES test_localizer_messages.cpp ${DUO_SOURCE_DIR}/localizer/app/localizer_messages.cpp
             LIBS duo_localizer duo_services LABELS localizer)
target_include_directories(localizer_messages_test PRIVATE ${DUO_SOURCE_DIR}/localizer/app)
