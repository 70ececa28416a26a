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
# A bounded sequence (sequence<T, N> name;) is read and written with its bound enforced:
# fastddsgen 2.3.0's code does not check it, and fastcdr resizes a sequence to the count it reads, one
# element per remaining byte at most (a 6 MB payload could claim 6 M points: 200 MB). Before each
# bounded member is read, the inserted code peeks at its count and refuses one over the bound
# (a NotEnoughMemoryException: the PubSubType then reports the sample as not deserialisable).
file(READ ${IDL_ROOT}/${IDL} idl_text)
string(REGEX MATCHALL "sequence<[^<>,]+,[ ]*[0-9]+[ ]*>[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*" bounded
       "${idl_text}")
file(READ ${tmp}/${stem}.cxx source)
foreach(member IN LISTS bounded)
  string(REGEX REPLACE ".*,[ ]*([0-9]+)[ ]*>[ \t\r\n]+([A-Za-z0-9_]+)$" "\\1;\\2" parts "${member}")
  list(GET parts 0 bound)
  list(GET parts 1 name)
  set(read "dcdr >> m_${name};")
  string(FIND "${source}" "${read}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${IDL}: no '${read}' in the generated deserializer (fastddsgen changed?)")
  endif()
  string(REPLACE "${read}" "{
        // cmake/RunFastddsgen.cmake: refuse a count over the IDL's bound before fastcdr
        // allocates that many elements.
        eprosima::fastcdr::Cdr::state before_count(dcdr);
        uint32_t count = 0;
        dcdr >> count;
        dcdr.setState(before_count);
        if (count > ${bound}u)
        {
            throw eprosima::fastcdr::exception::NotEnoughMemoryException(
                \"${name}: more than ${bound} elements\");
        }
    }
    ${read}" source "${source}")
  # And our writers do not send one: serialising it fails (the write fails, logged).
  set(write "scdr << m_${name};")
  string(FIND "${source}" "${write}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${IDL}: no '${write}' in the generated serializer (fastddsgen changed?)")
  endif()
  string(REPLACE "${write}" "if (m_${name}.size() > ${bound}u)
    {
        throw eprosima::fastcdr::exception::NotEnoughMemoryException(
            \"${name}: more than ${bound} elements\");
    }
    ${write}" source "${source}")
endforeach()
if(bounded)
  string(REPLACE "#include <fastcdr/Cdr.h>" "#include <fastcdr/Cdr.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>" source "${source}")
endif()
file(WRITE ${tmp}/${stem}.cxx "${source}")

foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
  file(COPY_FILE ${tmp}/${stem}${suffix} ${OUT_ROOT}/${rel_dir}/${stem}${suffix}
       ONLY_IF_DIFFERENT)
endforeach()
file(REMOVE_RECURSE ${tmp})
