# Tests of `duo` commands as real processes against the programs they talk to.
if(TARGET duo-bridge AND TARGET duo-controller)
  # duo stop (docs/control.md, "The latched stop"): two duo-bridge on emulated buses, a
  # duo-controller; SERIAL, since it runs several real-time processes at once.
  duo_add_test(NAME cli_stop_test SOURCES test_duo_stop.cpp
               LIBS duo_dynamixel_emulation duo_hardware_bridge duo_services duo_test_support
               LABELS cli TIMEOUT 90 SERIAL)
  add_dependencies(cli_stop_test duo duo-bridge duo-controller)
endif()

# The stop-to-wheels measurement of docs/performance.md (a tool, not a test).
if(TARGET duo-bridge)
  add_executable(duo-stop-latency stop_latency.cpp)
  target_link_libraries(duo-stop-latency PRIVATE duo_dynamixel_emulation duo_hardware_bridge
                                                 duo_services duo_test_support)
  set_target_properties(duo-stop-latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endif()

# The graph commands' DDS-free half (cli/src/graph/): no participant.
duo_add_test(NAME cli_graph_view_test SOURCES test_graph_view.cpp LIBS duo_graph_view LABELS cli)

# duo topic list|info and duo node list|info against nodes of the test process.
duo_add_test(NAME cli_graph_test SOURCES test_duo_graph.cpp
             LIBS duo_services duo_test_support LABELS cli TIMEOUT 120)
add_dependencies(cli_graph_test duo)

# duo topic hz|bw's statistics (cli/src/graph/topic_stats.*): synthetic arrival times.
duo_add_test(NAME cli_topic_stats_test SOURCES test_topic_stats.cpp LIBS duo_graph_view LABELS cli)

# duo topic hz|bw against a publisher of the test process at a known rate.
duo_add_test(NAME cli_topic_rate_test SOURCES test_duo_topic_rate.cpp
             LIBS duo_services duo_test_support LABELS cli TIMEOUT 120)
add_dependencies(cli_topic_rate_test duo)

# The message table of duo topic echo|pub (cli/message/), without DDS.
duo_add_test(NAME cli_message_test SOURCES test_message_schema.cpp LIBS duo_message LABELS cli)

# duo node list|info against the whole simulated duo (every program its own process).
if(TARGET duo-sim AND TARGET duo-planner)
  duo_add_test(NAME cli_node_on_sim_test SOURCES test_duo_node_on_sim.cpp
               LIBS duo_test_support LABELS cli TIMEOUT 180 SERIAL)
  add_dependencies(cli_node_on_sim_test duo duo-sim duo-bridge duo-controller duo-localizer
                   duo-planner)
endif()

# duo status's screen (cli/src/status/): made-up samples on a fake clock.
duo_add_test(NAME cli_status_board_test SOURCES test_status_board.cpp LIBS duo_status_board
             LABELS cli)

# duo status against the duo on the simulator (duo-sim, two duo-bridge, two duo-controller);
# SERIAL, since it runs several real-time processes at once.
duo_add_test(NAME cli_status_test SOURCES test_duo_status.cpp LIBS duo_test_support LABELS cli
             TIMEOUT 240 SERIAL)
add_dependencies(cli_status_test duo duo-sim duo-bridge duo-controller)

# duo topic echo's decoder: every type of idl/ as Fast DDS serializes it (tests/services'
# filler and the generated type support), and hostile samples.
duo_add_test(NAME cli_message_decode_test SOURCES test_message_decode.cpp
             LIBS duo_message duo_msgs_typesupport LABELS cli)
target_include_directories(cli_message_decode_test PRIVATE ${DUO_SOURCE_DIR}/tests/services)

# duo topic echo's printer (ros2 topic echo's YAML and CSV), without DDS.
duo_add_test(NAME cli_message_print_test SOURCES test_message_print.cpp LIBS duo_message
             LABELS cli)

# duo topic delay's stamp lookup and statistics, without DDS.
duo_add_test(NAME cli_message_delay_test SOURCES test_message_delay.cpp LIBS duo_message
             LABELS cli)

# duo topic echo|delay against publishers of the test process (and a raw Fast DDS writer of
# types that are not ours); every type of idl/ once.
duo_add_test(NAME cli_topic_echo_test SOURCES test_duo_topic_echo.cpp
             LIBS duo_message duo_msgs_typesupport duo_services duo_common duo_test_support
             LABELS cli TIMEOUT 120)
target_include_directories(cli_topic_echo_test PRIVATE ${DUO_SOURCE_DIR}/tests/services)
add_dependencies(cli_topic_echo_test duo)

# duo topic pub's encoder: byte for byte what Fast DDS's generated type support writes.
duo_add_test(NAME cli_message_encode_test SOURCES test_message_encode.cpp
             LIBS duo_message tetherduo::msgs_typesupport LABELS cli)
target_include_directories(cli_message_encode_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../services)

# duo topic pub's YAML (cli/message/yaml_reader.*): what it takes and the one line it refuses.
duo_add_test(NAME cli_message_yaml_test SOURCES test_message_yaml.cpp LIBS duo_message LABELS cli)

# duo topic pub against typed readers of the test process and a duo-bridge on an emulated bus.
if(TARGET duo-bridge)
  duo_add_test(NAME cli_topic_pub_test SOURCES test_duo_topic_pub.cpp
               LIBS duo_dynamixel_emulation duo_hardware_bridge duo_services duo_test_support
               LABELS cli TIMEOUT 180)
  add_dependencies(cli_topic_pub_test duo duo-bridge)
endif()
