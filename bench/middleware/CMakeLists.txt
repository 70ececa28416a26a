add_executable(bench-pingpong pingpong.cpp)
target_link_libraries(bench-pingpong PRIVATE duo_services)
