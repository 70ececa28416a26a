add_executable(bench-pingpong pingpong.cpp)
# The raw Fast DDS half of the comparison uses Fast DDS and the type support directly.
target_link_libraries(bench-pingpong PRIVATE duo_services tetherduo::msgs_typesupport)
