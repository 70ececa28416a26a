# tetherduo::core: scenarios, grids, distance fields, map images, the feasibility checker: what
# the planner, the simulator, the CLI and the localiser on the robots all build on. No DDS.
add_library(duo_core
  src/distance_field.cpp
  src/feasibility.cpp
  src/geometry.cpp
  src/grid.cpp
  src/map_image.cpp
  src/object_circles.cpp
  src/obstacle_distance.cpp
  src/optimizer_summary.cpp
  src/plan_names.cpp
  src/raycast.cpp
  src/scenario_reader.cpp
  src/scenario_rules.cpp)
target_include_directories(duo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_core PUBLIC Eigen3::Eigen duo_common)
# PNG maps need libpng, which a robot-only build may lack (cmake/Dependencies.cmake).
if(TARGET PNG::PNG)
  target_sources(duo_core PRIVATE src/map_image_png.cpp)
  target_link_libraries(duo_core PRIVATE PNG::PNG)
else()
  target_sources(duo_core PRIVATE src/map_image_no_png.cpp)
endif()
add_library(tetherduo::core ALIAS duo_core)
duo_dds_free(duo_core)

# tetherduo::core_io: plan files (JSON) and plots (cairo): what the desktop tools read and
# write, apart so that the robots' programs build without nlohmann-json and cairo.
if(NOT DUO_ROBOT_ONLY)
  add_library(duo_core_io src/cairo_file.cpp src/chart.cpp src/plan_json.cpp src/plot.cpp)
  target_link_libraries(duo_core_io PUBLIC duo_core
                                    PRIVATE nlohmann_json::nlohmann_json PNG::PNG PkgConfig::CAIRO)
  add_library(tetherduo::core_io ALIAS duo_core_io)
  duo_dds_free(duo_core_io)
endif()
