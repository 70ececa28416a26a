# tetherduo::hardware_bridge: Dynamixel Protocol 2.0, the XM430 wheel driver, the bridge's
# safety logic and the emulated servo bus. No DDS: the thin program duo-bridge adds it.
file(GLOB duo_hardware_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_hardware_bridge ${duo_hardware_bridge_sources})
target_include_directories(duo_hardware_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_hardware_bridge PUBLIC duo_common Threads::Threads PRIVATE util)
add_library(tetherduo::hardware_bridge ALIAS duo_hardware_bridge)
duo_dds_free(duo_hardware_bridge)

if(TARGET duo_services AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/duo_bridge.cpp)
  add_executable(duo-bridge app/duo_bridge.cpp app/bridge_messages.cpp)
  target_link_libraries(duo-bridge PRIVATE duo_hardware_bridge duo_services)
endif()
