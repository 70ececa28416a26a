# cmake -P helper: runs fastddsgen on one IDL file and keeps only that file's own outputs.
# fastddsgen also regenerates every included IDL next to the output; we drop those so each
# type is compiled exactly once, from its own package folder.
# Inputs: FASTDDSGEN, IDL_ROOT, IDL (path relative to IDL_ROOT), OUT_ROOT.
get_filename_component(rel_dir ${IDL} DIRECTORY)
get_filename_component(stem ${IDL} NAME_WE)
set(tmp ${OUT_ROOT}/.tmp/${rel_dir}/${stem})
file(REMOVE_RECURSE ${tmp})
file(MAKE_DIRECTORY ${tmp} ${OUT_ROOT}/${rel_dir})
execute_process(
  COMMAND ${FASTDDSGEN} -typeros2 -cs -replace -I ${IDL_ROOT} -d ${tmp} -t ${tmp}
          ${IDL_ROOT}/${IDL}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${tmp}/${stem}.h)
  message(FATAL_ERROR "fastddsgen failed on ${IDL}:\n${out}\n${err}")
endif()
# The message header includes <fastrtps/utils/fixed_size_string.hpp> whether or not the type
# has a bounded string: drop the include when it is unused, so a message struct (and so the
# middleware's public headers, which include them) reaches no Fast DDS header. A bounded string
# would need it back, and with it Fast DDS in every user of the messages: refuse it here.
file(READ ${tmp}/${stem}.h header)
set(fixed_string_include "#include <fastrtps/utils/fixed_size_string.hpp>")
string(REPLACE "${fixed_string_include}" "" stripped "${header}")
if(stripped MATCHES "fixed_string|fastrtps|fastdds")
  message(FATAL_ERROR "${IDL}: its generated header needs Fast DDS (a bounded string?); the "
                      "message types must stay DDS-free (docs/middleware.md)")
endif()
file(WRITE ${tmp}/${stem}.h "${stripped}")
foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
  file(COPY_FILE ${tmp}/${stem}${suffix} ${OUT_ROOT}/${rel_dir}/${stem}${suffix}
       ONLY_IF_DIFFERENT)
endforeach()
file(REMOVE_RECURSE ${tmp})
