# tetherduo::sim: the physics world on Box2D (no DDS), the simulated clock, the emulated servo
# pairs and LDS-01 scanners on ptys (tetherduo::dynamixel_emulation, tetherduo::lds_emulation),
# pacing and the trace. The thin program
# duo-sim in app/ adds the topics.
file(GLOB duo_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_sim ${duo_sim_sources})
target_include_directories(duo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_sim PUBLIC duo_core duo_common duo_dynamixel_emulation duo_lds_emulation
                              PRIVATE box2d::box2d nlohmann_json::nlohmann_json)
add_library(tetherduo::sim ALIAS duo_sim)
duo_dds_free(duo_sim)

if(TARGET duo_services)
  add_executable(duo-sim app/duo_sim.cpp)
  target_link_libraries(duo-sim PRIVATE duo_sim duo_services nlohmann_json::nlohmann_json)
endif()
