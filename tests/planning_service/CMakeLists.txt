duo_add_test(NAME planning_service_codec_test SOURCES test_request_codec.cpp test_error_code.cpp
             LIBS duo_planner_service)
duo_add_test(NAME planning_service_test SOURCES test_planning_service.cpp
             LIBS duo_planner_service duo_test_support TIMEOUT 300)
add_dependencies(planning_service_test duo-planner duo)
duo_add_test(NAME planning_service_config_test SOURCES test_service_config.cpp
             LIBS duo_planner_service duo_test_support)
add_dependencies(planning_service_config_test duo-planner duo)
