# tetherduo::lds_emulation: an emulated LDS-01 on a pseudo-terminal, for the tests and the
# simulator's scanner. Apart from tetherduo::localizer so that what runs on the robots carries
# no emulator.
file(GLOB duo_lds_emulation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_lds_emulation ${duo_lds_emulation_sources})
target_include_directories(duo_lds_emulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public: the header uses the production protocol (Reading, the packet constants).
target_link_libraries(duo_lds_emulation PUBLIC duo_localizer Threads::Threads
                                        PRIVATE duo_common util)
add_library(tetherduo::lds_emulation ALIAS duo_lds_emulation)
duo_dds_free(duo_lds_emulation)
