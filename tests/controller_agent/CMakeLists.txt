# The controller agent's tests. Suites are named Controller* so `ctest -R Controller` runs them.
duo_add_test(NAME controller_dynamics_test SOURCES test_dynamics.cpp LIBS duo_controller)
duo_add_test(NAME controller_reference_test SOURCES test_reference.cpp LIBS duo_controller)
target_include_directories(controller_reference_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_closed_loop_test SOURCES test_closed_loop.cpp LIBS duo_controller
             TIMEOUT 120)
target_include_directories(controller_closed_loop_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_law_test SOURCES test_controllers.cpp LIBS duo_controller)
target_include_directories(controller_law_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_agent_test SOURCES test_agent.cpp test_agent_config.cpp
             LIBS duo_controller)
target_include_directories(controller_agent_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
