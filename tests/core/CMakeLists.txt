# Tests of tetherduo::core: one executable per unit.
duo_add_test(NAME core_distance_field_test SOURCES test_distance_field.cpp test_obstacle_distance.cpp
             LIBS duo_core LABELS core)
duo_add_test(NAME core_scenario_test SOURCES test_scenario.cpp test_map_image.cpp
             test_object_circles.cpp LIBS duo_core PNG::PNG LABELS core)
duo_add_test(NAME core_plan_json_test SOURCES test_plan_json.cpp
             LIBS duo_core_io nlohmann_json::nlohmann_json LABELS core)
duo_add_test(NAME core_feasibility_test SOURCES test_feasibility.cpp LIBS duo_core LABELS core)
duo_add_test(NAME core_geometry_test SOURCES test_geometry.cpp test_raycast.cpp LIBS duo_core
             LABELS core)
duo_add_test(NAME core_plot_test SOURCES test_plot.cpp LIBS duo_core_io LABELS core)
duo_add_test(NAME core_chart_test SOURCES test_chart.cpp LIBS duo_core_io LABELS core)
# The operator's view: runs the real `duo` program.
duo_add_test(NAME core_cmd_check_test SOURCES test_cmd_check.cpp
             LIBS duo_core_io duo_test_support LABELS core)
add_dependencies(core_cmd_check_test duo)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fuzz ${CMAKE_CURRENT_BINARY_DIR}/../fuzz)
