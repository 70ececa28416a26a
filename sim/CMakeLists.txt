# tetherduo::sim: the physics world on Box2D (no DDS, no threads), the emulated servos' coupling
# and the trace; the thin program duo-sim in app/ adds the pseudo-terminals and the topics.
file(GLOB duo_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_sim ${duo_sim_sources})
target_include_directories(duo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_sim PUBLIC duo_core duo_common
                              PRIVATE box2d::box2d nlohmann_json::nlohmann_json)
add_library(tetherduo::sim ALIAS duo_sim)
