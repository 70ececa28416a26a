# Two libraries:
#  - tetherduo::common: logging, config, the program skeleton, rate loops, systemd. No DDS:
#    the DDS-free component libraries link it.
#  - tetherduo::services: the middleware on Fast DDS (nodes, pub/sub, request/reply, QoS).

add_library(duo_common
  src/log.cpp
  src/config.cpp
  src/app.cpp
  src/rate_loop.cpp
  src/domain_lock.cpp)
target_include_directories(duo_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_common PUBLIC spdlog::spdlog yaml-cpp CLI11::CLI11 Threads::Threads
                                 PRIVATE PkgConfig::SYSTEMD)
target_compile_definitions(duo_common PRIVATE DUO_VERSION="${PROJECT_VERSION}")
add_library(tetherduo::common ALIAS duo_common)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/node.cpp)
  file(GLOB duo_services_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/dds/*.cpp)
  add_library(duo_services ${duo_services_sources} src/node.cpp)
  target_include_directories(duo_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(duo_services PUBLIC duo_common tetherduo::msgs fastrtps fastcdr)
  add_library(tetherduo::services ALIAS duo_services)
endif()

# Example programs: two processes (or machines) on one domain exchanging messages.
if(TARGET duo_services)
  add_executable(duo-example-talker examples/talker.cpp)
  target_link_libraries(duo-example-talker PRIVATE duo_services)
  add_executable(duo-example-listener examples/listener.cpp)
  target_link_libraries(duo-example-listener PRIVATE duo_services)
endif()
