duo_add_test(NAME services_qos_test SOURCES test_qos_events.cpp
             LIBS duo_services duo_test_support)
duo_add_test(NAME services_service_test SOURCES test_service.cpp
             LIBS duo_services duo_test_support)
# ROS 2's discovery data, DDS-free (ros_discovery.hpp); its DDS side is tests/ros2_interop.
duo_add_test(NAME services_ros_discovery_test SOURCES test_ros_discovery.cpp LIBS duo_services)
# Node::graph() beside a bare Fast DDS participant made as rmw_fastrtps Humble makes one.
duo_add_test(NAME services_ros_discovery_graph_test SOURCES test_ros_discovery_graph.cpp
             LIBS duo_services tetherduo::msgs_typesupport duo_test_support)
# The middleware's reading of Fast DDS's security refusals (a private header of services/src).
duo_add_test(NAME services_security_log_test SOURCES test_security_log.cpp LIBS duo_services)
target_include_directories(services_security_log_test PRIVATE ${PROJECT_SOURCE_DIR}/services/src)
duo_add_test(NAME services_request_worker_test SOURCES test_request_worker.cpp
             LIBS duo_services duo_test_support)
duo_add_test(NAME services_processes_test SOURCES test_two_processes.cpp
             LIBS duo_test_support)
# The clock offset of the mission preflight (estimator, DUO_TEST_CLOCK_SHIFT_MS, duo-controller).
duo_add_test(NAME services_clock_test SOURCES test_clock_sync.cpp
             LIBS duo_services duo_test_support)
if(TARGET duo-controller)
  add_dependencies(services_clock_test duo-controller)
endif()

add_executable(services_silent_server programs/silent_server.cpp)
target_link_libraries(services_silent_server PRIVATE duo_services)
set_target_properties(services_silent_server PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(services_service_test services_silent_server)

# A fresh latched /duo/plan writer and a plan reader, as separate processes (test_latched_plan).
foreach(program plan_writer plan_reader)
  add_executable(services_${program} programs/${program}.cpp)
  target_link_libraries(services_${program} PRIVATE duo_services)
  set_target_properties(services_${program} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endforeach()
duo_add_test(NAME services_latched_plan_test SOURCES test_latched_plan.cpp
             LIBS duo_test_support TIMEOUT 300)
add_dependencies(services_latched_plan_test services_plan_writer services_plan_reader)
# A process in the place of one killed mid-message still hears (services/src/dds/participant_id).
duo_add_test(NAME services_participant_id_test SOURCES test_participant_id.cpp LIBS duo_services)
target_include_directories(services_participant_id_test PRIVATE ${PROJECT_SOURCE_DIR}/services/src)
duo_add_test(NAME services_restart_after_kill_test SOURCES test_restart_after_kill.cpp
             LIBS duo_test_support duo_services)
target_include_directories(services_restart_after_kill_test PRIVATE ${PROJECT_SOURCE_DIR}/services/src)
add_dependencies(services_restart_after_kill_test services_plan_writer services_plan_reader)
add_dependencies(services_processes_test duo-example-talker duo-example-listener)

# No public header of the middleware reaches Fast DDS, directly or through another header
# (ours or a generated message header), with the include path a user of duo_services gets.
file(GLOB_RECURSE services_public_headers CONFIGURE_DEPENDS
     ${DUO_SOURCE_DIR}/services/include/*.hpp)
duo_add_include_check(NAME services.PublicHeadersIncludeNoFastDds TARGET duo_services INTERFACE
                      FILES ${services_public_headers} FORBID "${DUO_FAST_DDS_HEADERS}")

# A writer built with an unbounded copy of DuoPlan (same DDS type name), as a foreign
# participant's would be: the oversize plan of tests/controller_agent/test_plan_limits.cpp.
set(unbounded_gen ${CMAKE_CURRENT_BINARY_DIR}/unbounded_plan)
set(unbounded_outputs ${unbounded_gen}/UnboundedDuoPlan.h ${unbounded_gen}/UnboundedDuoPlan.cxx
                      ${unbounded_gen}/UnboundedDuoPlanPubSubTypes.h
                      ${unbounded_gen}/UnboundedDuoPlanPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${unbounded_outputs}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${unbounded_gen}/all
  COMMAND ${CMAKE_COMMAND} -E make_directory ${unbounded_gen}/all
  COMMAND ${FASTDDSGEN} -typeros2 -cs -replace -I ${DUO_SOURCE_DIR}/idl -d ${unbounded_gen}/all
          -t ${unbounded_gen}/all ${CMAKE_CURRENT_SOURCE_DIR}/idl/UnboundedDuoPlan.idl
  # Only its own files: the included types come from duo_msgs.
  COMMAND ${CMAKE_COMMAND} -E copy ${unbounded_gen}/all/UnboundedDuoPlan.h
          ${unbounded_gen}/all/UnboundedDuoPlan.cxx ${unbounded_gen}/all/UnboundedDuoPlanPubSubTypes.h
          ${unbounded_gen}/all/UnboundedDuoPlanPubSubTypes.cxx ${unbounded_gen}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/UnboundedDuoPlan.idl
  COMMENT "fastddsgen UnboundedDuoPlan.idl"
  VERBATIM)
add_executable(services_unbounded_plan_writer programs/unbounded_plan_writer.cpp
               ${unbounded_gen}/UnboundedDuoPlan.cxx ${unbounded_gen}/UnboundedDuoPlanPubSubTypes.cxx)
set_source_files_properties(${unbounded_gen}/UnboundedDuoPlan.cxx
                            ${unbounded_gen}/UnboundedDuoPlanPubSubTypes.cxx PROPERTIES COMPILE_OPTIONS -w)
target_include_directories(services_unbounded_plan_writer SYSTEM PRIVATE ${unbounded_gen})
target_link_libraries(services_unbounded_plan_writer PRIVATE duo_common duo_msgs fastrtps fastcdr)
set_target_properties(services_unbounded_plan_writer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The round trips, and a sample of the unbounded copy read as the bounded type.
duo_add_test(NAME services_messages_test SOURCES test_message_roundtrip.cpp
             ${unbounded_gen}/UnboundedDuoPlan.cxx ${unbounded_gen}/UnboundedDuoPlanPubSubTypes.cxx
             LIBS duo_services tetherduo::msgs_typesupport duo_test_support)
target_include_directories(services_messages_test SYSTEM PRIVATE ${unbounded_gen})

# Raw (generic) subscriptions: the bytes as on the wire, beside a typed reader of the type.
duo_add_test(NAME services_raw_test SOURCES test_raw_subscription.cpp
             LIBS duo_services tetherduo::msgs_typesupport duo_test_support)
