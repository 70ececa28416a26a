# Keeps the DDS-free libraries DDS-free, by construction rather than by review.
#
# duo_dds_free(<target>): <target> must never reach Fast DDS. At the end of the configure step
# its link closure is walked, and the configure fails when it contains Fast DDS (fastrtps,
# fastcdr), the middleware (duo_services) or the DDS message code (duo_msgs,
# duo_msgs_typesupport), naming the chain that brings it in. With the tests on, it also adds
# the CTest test dds_free.<target>: every source of the target and every header in its own
# include folders is preprocessed with the target's include path, and the test fails when any
# of them includes a Fast DDS header (or a generated message header), printing the include
# chain. A header that only sits on /usr/include needs no linking to be included, which is why
# the link check alone is not enough.
#
# duo_add_include_check(NAME <test> TARGET <target> [INTERFACE] FILES <files...>
#                       FORBID <regex>): the same test on any files, with <target>'s include
# path (with INTERFACE: what a user of <target> gets), failing on any included file whose path
# matches <regex>.

set(DUO_FAST_DDS_HEADERS "/(fastdds|fastrtps|fastcdr)/")
set(_duo_dds_free_dir ${CMAKE_CURRENT_LIST_DIR})

function(duo_dds_free target)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "duo_dds_free: no target ${target}")
  endif()
  # Deferred to the end of the top-level directory, so that links added after this call (from
  # any directory) are seen too. (A deferred call expands its arguments when it runs: EVAL
  # puts the target's name in now.)
  cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${CMAKE_SOURCE_DIR}]]
                                           CALL _duo_dds_free_check [[${target}]])")
endfunction()

# The targets (and plain library names) a DDS-free target must not reach.
set(_duo_dds_targets fastrtps fastcdr duo_services duo_msgs duo_msgs_typesupport)
set(_duo_dds_library_regex "(^|[/ -])(-l)?(lib)?(fastrtps|fastcdr|fastdds)([.-]|$)")

# Strips what CMake wraps link items in: $<LINK_ONLY:x> (a static library's private link) and
# the ::@(directory) markers of links made from another directory.
function(_duo_link_item item out)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
  string(REGEX REPLACE "::@\\(.*\\)$" "" item "${item}")
  if(item MATCHES "^::@")
    set(item "")
  endif()
  if(TARGET "${item}")
    get_target_property(aliased "${item}" ALIASED_TARGET)
    if(aliased)
      set(item "${aliased}")
    endif()
  endif()
  set(${out} "${item}" PARENT_SCOPE)
endfunction()

function(_duo_dds_free_check target)
  # Breadth-first over LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES; via_<t> remembers who
  # brought <t> in, to print the chain.
  set(queue ${target})
  set(seen ${target})
  while(queue)
    list(POP_FRONT queue current)
    set(items)
    get_target_property(type ${current} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(link ${current} LINK_LIBRARIES)
      if(link)
        list(APPEND items ${link})
      endif()
    endif()
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND items ${interface})
    endif()
    foreach(raw IN LISTS items)
      _duo_link_item("${raw}" item)
      if(item STREQUAL "" OR item IN_LIST seen)
        continue()
      endif()
      list(APPEND seen "${item}")
      set(via_${item} ${current})
      if(item IN_LIST _duo_dds_targets OR
         (NOT TARGET "${item}" AND item MATCHES "${_duo_dds_library_regex}"))
        set(chain "${item}")
        set(up ${current})
        while(up)
          set(chain "${up} -> ${chain}")
          set(up ${via_${up}})
        endwhile()
        # SEND_ERROR: the configure fails (nothing is generated), but every violation is told.
        message(SEND_ERROR
          "${target} must stay DDS-free (docs/middleware.md), but it links ${item}: ${chain}. "
          "Only the thin programs (app/) link the middleware.")
        return()
      endif()
      if(TARGET "${item}")
        list(APPEND queue "${item}")
      endif()
    endforeach()
  endwhile()

  if(NOT DUO_BUILD_TESTS)
    return()
  endif()
  # Its sources, and the headers in its own include folders (those under its source folder).
  get_target_property(source_dir ${target} SOURCE_DIR)
  get_target_property(sources ${target} SOURCES)
  get_target_property(include_dirs ${target} INCLUDE_DIRECTORIES)
  set(files)
  foreach(s IN LISTS sources)
    if(s MATCHES "\\.(c|cc|cpp|cxx|h|hpp)$")
      cmake_path(ABSOLUTE_PATH s BASE_DIRECTORY ${source_dir})
      list(APPEND files ${s})
    endif()
  endforeach()
  foreach(dir IN LISTS include_dirs)
    cmake_path(IS_PREFIX source_dir "${dir}" NORMALIZE own)
    if(own)
      file(GLOB_RECURSE headers ${dir}/*.hpp ${dir}/*.h)
      list(APPEND files ${headers})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES files)
  duo_add_include_check(NAME dds_free.${target} TARGET ${target} FILES ${files}
                        FORBID "${DUO_FAST_DDS_HEADERS}|^${CMAKE_BINARY_DIR}/idl/")
endfunction()

function(duo_add_include_check)
  cmake_parse_arguments(ARG "INTERFACE" "NAME;TARGET;FORBID" "FILES" ${ARGN})
  if(ARG_INTERFACE)
    set(includes "$<TARGET_PROPERTY:${ARG_TARGET},INTERFACE_INCLUDE_DIRECTORIES>")
    set(defines "$<TARGET_PROPERTY:${ARG_TARGET},INTERFACE_COMPILE_DEFINITIONS>")
    set(options "$<TARGET_PROPERTY:${ARG_TARGET},INTERFACE_COMPILE_OPTIONS>")
  else()
    set(includes "$<TARGET_PROPERTY:${ARG_TARGET},INCLUDE_DIRECTORIES>")
    set(defines "$<TARGET_PROPERTY:${ARG_TARGET},COMPILE_DEFINITIONS>")
    set(options "$<TARGET_PROPERTY:${ARG_TARGET},COMPILE_OPTIONS>")
  endif()
  # The include path is known only at generate time (usage requirements of the whole link
  # closure): write it, with everything else the check needs, to a file the test reads.
  set(args ${CMAKE_BINARY_DIR}/include_checks/${ARG_NAME}.cmake)
  file(GENERATE OUTPUT ${args} CONTENT
"set(compiler [==[${CMAKE_CXX_COMPILER}]==])
set(standard [==[${CMAKE_CXX_STANDARD}]==])
set(includes [==[${includes}]==])
set(defines [==[${defines}]==])
set(options [==[${options}]==])
set(files [==[${ARG_FILES}]==])
set(forbid [==[${ARG_FORBID}]==])
")
  add_test(NAME ${ARG_NAME}
           COMMAND ${CMAKE_COMMAND} -DARGS=${args} -P ${_duo_dds_free_dir}/CheckIncludes.cmake)
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "dds-free" TIMEOUT 300)
endfunction()
