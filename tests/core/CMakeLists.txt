# Tests of tetherduo::core: one executable per unit.
duo_add_test(NAME core_distance_field_test SOURCES test_distance_field.cpp LIBS duo_core LABELS core)
duo_add_test(NAME core_scenario_test SOURCES test_scenario.cpp test_map_image.cpp
             test_object_circles.cpp LIBS duo_core PNG::PNG LABELS core)
duo_add_test(NAME core_plan_json_test SOURCES test_plan_json.cpp
             LIBS duo_core nlohmann_json::nlohmann_json LABELS core)
duo_add_test(NAME core_feasibility_test SOURCES test_feasibility.cpp LIBS duo_core LABELS core)
