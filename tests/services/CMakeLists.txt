duo_add_test(NAME services_messages_test SOURCES test_message_roundtrip.cpp
             LIBS duo_services tetherduo::msgs_typesupport duo_test_support)
duo_add_test(NAME services_qos_test SOURCES test_qos_events.cpp
             LIBS duo_services duo_test_support)
duo_add_test(NAME services_service_test SOURCES test_service.cpp
             LIBS duo_services duo_test_support)
duo_add_test(NAME services_processes_test SOURCES test_two_processes.cpp
             LIBS duo_test_support)

add_executable(services_silent_server programs/silent_server.cpp)
target_link_libraries(services_silent_server PRIVATE duo_services)
set_target_properties(services_silent_server PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(services_service_test services_silent_server)
add_dependencies(services_processes_test duo-example-talker duo-example-listener)

# No public header of the middleware reaches Fast DDS, directly or through another header
# (ours or a generated message header), with the include path a user of duo_services gets.
file(GLOB_RECURSE services_public_headers CONFIGURE_DEPENDS
     ${DUO_SOURCE_DIR}/services/include/*.hpp)
duo_add_include_check(NAME services.PublicHeadersIncludeNoFastDds TARGET duo_services INTERFACE
                      FILES ${services_public_headers} FORBID "${DUO_FAST_DDS_HEADERS}")
