# tetherduo::core: scenarios, grids, distance fields, plan files, the feasibility checker and
# plots. No DDS: the planner, the simulator and the CLI all build on it.
file(GLOB duo_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_core ${duo_core_sources})
target_include_directories(duo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_core PUBLIC Eigen3::Eigen duo_common
                               PRIVATE nlohmann_json::nlohmann_json PNG::PNG PkgConfig::CAIRO)
add_library(tetherduo::core ALIAS duo_core)
duo_dds_free(duo_core)
