# tetherduo::services: the middleware on Fast DDS (nodes, pub/sub, request/reply, QoS).
# The DDS-free common library is ../common.

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/node.cpp)
  file(GLOB duo_services_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/dds/*.cpp)
  add_library(duo_services ${duo_services_sources} src/node.cpp src/clock_sync.cpp
                           src/stop_message.cpp src/request_worker.cpp src/planar_orientation.cpp
                           src/ros_discovery.cpp)
  target_include_directories(duo_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # Fast DDS is an implementation detail: no public header includes it (tested by
  # services.PublicHeadersIncludeNoFastDds), so it and the type supports link privately. The
  # message structs are part of the API.
  target_link_libraries(duo_services PUBLIC duo_common tetherduo::msgs
                                     PRIVATE tetherduo::msgs_typesupport duo_security fastrtps fastcdr)
  add_library(tetherduo::services ALIAS duo_services)
endif()

# Example programs: two processes (or machines) on one domain exchanging messages.
if(TARGET duo_services)
  add_executable(duo-example-talker examples/talker.cpp)
  target_link_libraries(duo-example-talker PRIVATE duo_services)
  add_executable(duo-example-listener examples/listener.cpp)
  target_link_libraries(duo-example-listener PRIVATE duo_services)
endif()
