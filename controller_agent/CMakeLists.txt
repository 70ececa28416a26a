# tetherduo::controller: WMR dynamics, references from plans, the model-based and MRAC
# trajectory-tracking controllers and the agent's safety state machine. No DDS inside: the
# thin program duo-controller (app/) converts messages at the edge.
add_library(duo_controller
  src/robot_params.cpp
  src/dynamics.cpp
  src/plant.cpp
  src/cubic_spline.cpp
  src/reference.cpp
  src/tracking_law.cpp
  src/tracking_controller.cpp
  src/model_based_controller.cpp
  src/mrac_controller.cpp
  src/agent_config.cpp
  src/agent_state.cpp
  src/agent.cpp
  src/control_loop.cpp)
target_include_directories(duo_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duo_controller PUBLIC Eigen3::Eigen duo_common)
add_library(tetherduo::controller ALIAS duo_controller)
duo_dds_free(duo_controller)

# The thin DDS program.
if(TARGET duo_services)
  add_executable(duo-controller app/duo_controller.cpp app/messages.cpp)
  target_link_libraries(duo-controller PRIVATE duo_controller duo_services)
endif()
