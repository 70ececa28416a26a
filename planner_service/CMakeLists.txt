# tetherduo::planner: the gathering planner of the paper's Sec. II (centerline, baseline,
# Algorithm 1 on Ipopt, net-length estimate). No DDS: the planning service program in app/
# (a later issue) and `duo plan` both build on it. Ipopt stays private.
file(GLOB duo_planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_subdirectory(kkt)
add_library(duo_planner ${duo_planner_sources})
target_include_directories(duo_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duo_planner PUBLIC duo_core duo_common Eigen3::Eigen
                                  PRIVATE PkgConfig::IPOPT Threads::Threads duo_kkt_pardiso)
add_library(tetherduo::planner ALIAS duo_planner)
duo_dds_free(duo_planner)

# The planning service program comes with its own issue (app/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
