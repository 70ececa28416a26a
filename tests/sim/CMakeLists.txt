# Tests of tetherduo::sim and duo-sim. Physics first (no DDS), then the program.
duo_add_test(NAME sim_world_test SOURCES test_world_motion.cpp test_world_net.cpp
             test_world_contacts.cpp LIBS duo_sim LABELS sim TIMEOUT 120)
duo_add_test(NAME sim_geometry_test SOURCES test_map_rectangles.cpp test_net_layout.cpp
             test_polygon.cpp test_params.cpp LIBS duo_sim LABELS sim)
duo_add_test(NAME sim_runtime_test SOURCES test_pacer_clock.cpp test_servo_link.cpp
             test_setup_and_trace.cpp test_sim_reset.cpp test_lidar_link.cpp
             LIBS duo_sim duo_hardware_bridge duo_localizer duo_test_support
             nlohmann_json::nlohmann_json
             LABELS sim)
duo_add_test(NAME sim_program_test SOURCES test_duo_sim_program.cpp
             LIBS duo_sim duo_core duo_services duo_test_support LABELS sim TIMEOUT 120)
add_dependencies(sim_program_test duo-sim)
duo_add_test(NAME sim_bridge_test SOURCES test_bridge_on_sim.cpp
             LIBS duo_sim duo_hardware_bridge duo_services duo_test_support LABELS sim
             TIMEOUT 120)
add_dependencies(sim_bridge_test duo-sim)
if(TARGET duo-bridge)
  add_dependencies(sim_bridge_test duo-bridge)
endif()
duo_add_test(NAME sim_stack_test SOURCES test_stack_on_sim.cpp
             LIBS duo_services duo_test_support LABELS sim TIMEOUT 120 SERIAL)
add_dependencies(sim_stack_test duo-sim)
foreach(program IN ITEMS duo-bridge duo-controller)
  if(TARGET ${program})
    add_dependencies(sim_stack_test ${program})
  endif()
endforeach()
# duo sim reset against a running duo-sim, the wheels driven through the pty.
duo_add_test(NAME sim_reset_program_test SOURCES test_sim_reset_program.cpp
             LIBS duo_hardware_bridge duo_services duo_test_support LABELS sim TIMEOUT 120)
add_dependencies(sim_reset_program_test duo-sim duo)
