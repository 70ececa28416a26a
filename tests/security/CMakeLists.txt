# The keystore and the identity pre-flight (security/, DDS-free), checked against OpenSSL's own
# command line; and `duo security` as the operator runs it.
duo_add_test(NAME security_unit_test
             SOURCES test_roles.cpp test_keystore.cpp test_identity_check.cpp
                     test_permission_problem.cpp scratch.cpp
             LIBS duo_security duo_test_support LABELS security)
duo_add_test(NAME security_command_test SOURCES test_security_command.cpp scratch.cpp
             LIBS duo_security duo_test_support LABELS security)
add_dependencies(security_command_test duo)
# Fast DDS 2.9.1 itself on the keystore's files (participants with the programs' properties).
duo_add_test(NAME security_fast_dds_test SOURCES test_fast_dds_accepts.cpp scratch.cpp
             LIBS duo_security duo_test_support fastrtps fastcdr LABELS security TIMEOUT 180)
# DDS Security on our programs (docs/security.md), with keystores `duo security` makes once per
# test binary (test_keystores.cpp).
add_library(duo_security_test_keystores STATIC test_keystores.cpp scratch.cpp)
target_link_libraries(duo_security_test_keystores PUBLIC duo_test_support)
duo_add_test(NAME security_identity_at_start_test SOURCES test_identity_at_start.cpp
             LIBS duo_services duo_security_test_keystores duo_test_support LABELS security)
add_dependencies(security_identity_at_start_test duo duo-controller)
duo_add_test(NAME security_secured_bridge_test SOURCES test_secured_bridge.cpp
             LIBS duo_services duo_dynamixel_emulation duo_security_test_keystores duo_test_support
             LABELS security)
add_dependencies(security_secured_bridge_test duo duo-bridge)
duo_add_test(NAME security_secured_demo_test SOURCES test_secured_demo.cpp
             LIBS duo_services duo_security_test_keystores duo_test_support nlohmann_json::nlohmann_json
             LABELS security TIMEOUT 420 SERIAL)
add_dependencies(security_secured_demo_test duo duo-sim duo-bridge duo-controller duo-planner
                 duo-localizer)
