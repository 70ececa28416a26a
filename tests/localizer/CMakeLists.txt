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
