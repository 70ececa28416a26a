# tetherduo::hardware_bridge: Dynamixel Protocol 2.0, the XM430 wheel driver and the bridge's
# safety logic: what runs on the robots. No DDS: the thin program duo-bridge adds it. The
# emulated servos are a library of their own (emulation/, tetherduo::dynamixel_emulation).
file(GLOB duo_hardware_bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_hardware_bridge ${duo_hardware_bridge_sources})
target_include_directories(duo_hardware_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_hardware_bridge PUBLIC duo_common Threads::Threads)
add_library(tetherduo::hardware_bridge ALIAS duo_hardware_bridge)
duo_dds_free(duo_hardware_bridge)

if(NOT DUO_ROBOT_ONLY)
  add_subdirectory(emulation)
endif()

if(TARGET duo_services AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/duo_bridge.cpp)
  add_executable(duo-bridge app/duo_bridge.cpp app/bridge_messages.cpp)
  target_link_libraries(duo-bridge PRIVATE duo_hardware_bridge duo_services)
endif()
