duo_add_test(NAME mission_test SOURCES test_mcap_writer.cpp test_ros2msg.cpp LIBS duo_mission)
