# The DDS profiles (deploy/dds/) and TetherDuo across hosts (docs/operations.md, "Discovery
# across hosts"): every shipped profile loads and a broken one is refused; then four hosts made
# of network namespaces (needs root, skipped with one line without), through the Discovery
# Server, clean and with 10 % loss on one robot's link.
duo_add_test(NAME network_profiles_test SOURCES test_profiles.cpp
             LIBS duo_services fastrtps duo_test_support LABELS network)
add_dependencies(network_profiles_test duo-example-talker)
duo_add_test(NAME network_hosts_test SOURCES test_four_hosts.cpp hosts.cpp mcap_count.cpp
             LIBS duo_test_support nlohmann_json::nlohmann_json LABELS network TIMEOUT 200
             SERIAL)
add_dependencies(network_hosts_test duo duo-sim duo-bridge duo-controller duo-localizer
                 duo-planner)
