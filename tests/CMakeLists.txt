# Tests mirror the components: tests/<component>/test_<unit>.cpp.
add_subdirectory(support)
# packaging first: its tests are the slowest, and ctest starts tests in this order.
foreach(component IN ITEMS packaging idl common services core hardware_bridge localizer
                           controller_agent planner_service planning_service sim mission security mcap cli
                           ros2_interop demo deploy network)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

# The README's test command is what CI runs, verbatim.
add_test(NAME Repo.ReadmeTestCommandIsWhatCiRuns
         COMMAND bash -c "cmd=$(tail -n 1 .ci/run) && grep -qxF \"$cmd\" README.md"
         WORKING_DIRECTORY ${DUO_SOURCE_DIR})

# Every C++ file is formatted with the tree's .clang-format (scripts/format applies it).
add_test(NAME Repo.EveryFileIsFormatted COMMAND scripts/format --check
         WORKING_DIRECTORY ${DUO_SOURCE_DIR})
