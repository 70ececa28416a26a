# Recordings (`duo record`, docs/middleware.md "Recording") read back by independent readers:
# npm's @mcap/core and Foxglove's ROS 2 CDR decoder (check_mcap.mjs), installed by `npm ci`
# from package-lock.json into the build tree (the fixture mcap.npm_ci). No node or npm, or no
# registry: the tests fail saying so (scripts/install-deps installs node and npm).
find_program(DUO_NODE node)
find_program(DUO_NPM npm)
set(mcap_npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
if(DUO_NODE AND DUO_NPM)
  add_test(NAME mcap.npm_ci
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/npm_setup.sh ${DUO_NPM}
                   ${CMAKE_CURRENT_SOURCE_DIR} ${mcap_npm_dir})
else()
  add_test(NAME mcap.npm_ci
           COMMAND bash -c "echo 'error: node and npm are needed by the MCAP reader test \
(tests/mcap); scripts/install-deps installs them' >&2; exit 1")
endif()
set_tests_properties(mcap.npm_ci PROPERTIES FIXTURES_SETUP mcap_npm TIMEOUT 600)

# Not duo_add_test: its tests need the fixture, which discovered tests cannot be given.
add_executable(mcap_record_test test_record.cpp)
target_link_libraries(mcap_record_test PRIVATE duo_record duo_services duo_test_support
                                               nlohmann_json::nlohmann_json GTest::gtest_main)
set_target_properties(mcap_record_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
target_compile_definitions(mcap_record_test PRIVATE
  DUO_BIN_DIR="${CMAKE_BINARY_DIR}/bin" DUO_NODE="${DUO_NODE}"
  DUO_MCAP_CHECK="${mcap_npm_dir}/check_mcap.mjs")
add_dependencies(mcap_record_test duo)
add_test(NAME mcap.record COMMAND mcap_record_test)
set_tests_properties(mcap.record PROPERTIES FIXTURES_REQUIRED mcap_npm TIMEOUT 180)
