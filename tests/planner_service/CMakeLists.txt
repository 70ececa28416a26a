# Tests of tetherduo::planner: one executable per unit (the half-step NLP reaches into src/).
set(planner_src ${DUO_SOURCE_DIR}/planner_service/src)
duo_add_test(NAME planner_half_step_problem_test SOURCES test_half_step_problem.cpp LIBS duo_planner)
target_include_directories(planner_half_step_problem_test PRIVATE ${planner_src})
duo_add_test(NAME planner_costs_test SOURCES test_costs.cpp LIBS duo_planner)
duo_add_test(NAME planner_constraints_test SOURCES test_constraints.cpp LIBS duo_planner)
duo_add_test(NAME planner_centerline_test SOURCES test_centerline.cpp LIBS duo_planner)
duo_add_test(NAME planner_baseline_test SOURCES test_baseline.cpp LIBS duo_planner)
duo_add_test(NAME planner_net_length_test SOURCES test_net_length.cpp LIBS duo_planner)
