# tetherduo::dynamixel_emulation: emulated XM430 servos on a pseudo-terminal, their clock and
# motor models, for the tests, the bridge's benchmark and the simulator. Apart from
# tetherduo::hardware_bridge so that what runs on the robots carries no emulator.
file(GLOB duo_dynamixel_emulation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_dynamixel_emulation ${duo_dynamixel_emulation_sources})
target_include_directories(duo_dynamixel_emulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public: the headers use the production protocol, control table and parser.
target_link_libraries(duo_dynamixel_emulation PUBLIC duo_hardware_bridge Threads::Threads
                                              PRIVATE duo_common util)
add_library(tetherduo::dynamixel_emulation ALIAS duo_dynamixel_emulation)
