# tetherduo::localizer: the LDS-01 scanner's protocol and driver, scan matching on the known
# map, the fusion with wheel odometry: what localises a robot. No DDS: the thin program
# duo-localizer adds it. The emulated scanner is a library of its own (emulation/).
file(GLOB duo_localizer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(duo_localizer ${duo_localizer_sources})
target_include_directories(duo_localizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The driver reads the scanner with the bridge's SerialPort (termios, hang-up detection).
target_link_libraries(duo_localizer PUBLIC duo_common duo_core Eigen3::Eigen Threads::Threads
                                    PRIVATE duo_hardware_bridge)
add_library(tetherduo::localizer ALIAS duo_localizer)
duo_dds_free(duo_localizer)

if(NOT DUO_ROBOT_ONLY)
  add_subdirectory(emulation)
endif()

if(TARGET duo_services AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/duo_localizer.cpp)
  file(GLOB duo_localizer_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
  add_executable(duo-localizer ${duo_localizer_app_sources})
  target_link_libraries(duo-localizer PRIVATE duo_localizer duo_services)
endif()
