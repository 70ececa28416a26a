duo_add_test(NAME common_test SOURCES test_common.cpp test_config_fields.cpp test_input.cpp
             test_robot_description.cpp test_stop_latch.cpp test_dds_profile.cpp test_dds_security.cpp
             LIBS duo_common)
