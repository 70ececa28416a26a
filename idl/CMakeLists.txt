# The message types, generated from IDL by fastddsgen at build time (never committed), with
# ROS 2 type names (pkg::msg::dds_::Type_) so ROS 2 tools on the network can read them.
file(GLOB_RECURSE idl_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT idl_files)
set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_sources)
foreach(idl IN LISTS idl_files)
  get_filename_component(rel_dir ${idl} DIRECTORY)
  get_filename_component(stem ${idl} NAME_WE)
  set(outputs ${gen_root}/${rel_dir}/${stem}.h ${gen_root}/${rel_dir}/${stem}.cxx
              ${gen_root}/${rel_dir}/${stem}PubSubTypes.h
              ${gen_root}/${rel_dir}/${stem}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL_ROOT=${CMAKE_CURRENT_SOURCE_DIR}
            -DIDL=${idl} -DOUT_ROOT=${gen_root} -P ${DUO_SOURCE_DIR}/cmake/RunFastddsgen.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${idl} ${idl_files}
            ${DUO_SOURCE_DIR}/cmake/RunFastddsgen.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen ${idl}"
    VERBATIM)
  list(APPEND gen_sources ${gen_root}/${rel_dir}/${stem}.cxx
                          ${gen_root}/${rel_dir}/${stem}PubSubTypes.cxx)
endforeach()

add_library(duo_msgs ${gen_sources})
# Generated code is not ours: no warnings from it, and its headers are system headers.
target_compile_options(duo_msgs PRIVATE -w)
target_include_directories(duo_msgs SYSTEM PUBLIC ${gen_root})
target_link_libraries(duo_msgs PUBLIC fastrtps fastcdr)
add_library(tetherduo::msgs ALIAS duo_msgs)
