# The controller agent's tests. Suites are named Controller* so `ctest -R Controller` runs them.
duo_add_test(NAME controller_dynamics_test SOURCES test_dynamics.cpp LIBS duo_controller)
duo_add_test(NAME controller_reference_test SOURCES test_reference.cpp LIBS duo_controller)
target_include_directories(controller_reference_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_closed_loop_test SOURCES test_closed_loop.cpp LIBS duo_controller
             TIMEOUT 120)
target_include_directories(controller_closed_loop_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_law_test SOURCES test_controllers.cpp LIBS duo_controller)
target_include_directories(controller_law_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
duo_add_test(NAME controller_agent_test
             SOURCES test_agent.cpp test_agent_config.cpp test_agent_state.cpp
             test_control_loop.cpp test_start_handshake.cpp
             LIBS duo_controller)
target_include_directories(controller_agent_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Over DDS: the agents as real processes with a fake duo (plants, pose, odometry).
if(TARGET duo_services AND TARGET duo-controller)
  add_executable(duo-fake-duo fake_duo.cpp)
  target_link_libraries(duo-fake-duo PRIVATE duo_controller duo_services)
  set_target_properties(duo-fake-duo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  duo_add_test(NAME controller_process_test SOURCES test_processes.cpp
               LIBS duo_controller duo_services duo_test_support TIMEOUT 60)
  add_dependencies(controller_process_test duo-controller duo-fake-duo)
  # A plan over DuoPlan's bound, from a writer of an unbounded copy (tests/services).
  duo_add_test(NAME controller_plan_limits_test SOURCES test_plan_limits.cpp
               LIBS duo_services duo_test_support TIMEOUT 120)
  add_dependencies(controller_plan_limits_test duo-controller services_unbounded_plan_writer)
  duo_add_test(NAME controller_messages_test
               SOURCES test_messages.cpp ${DUO_SOURCE_DIR}/controller_agent/app/messages.cpp
               LIBS duo_controller duo_services)
  target_include_directories(controller_messages_test PRIVATE ${DUO_SOURCE_DIR}/controller_agent/app)
endif()
