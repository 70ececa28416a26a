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
