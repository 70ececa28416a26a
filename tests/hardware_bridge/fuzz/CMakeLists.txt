# The parser's libFuzzer target. The main build uses g++; libFuzzer needs clang, so this is a
# separate clang compile of the DDS-free protocol sources, made only when clang++ is found,
# with a bounded run registered as a test.
find_program(DUO_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT DUO_BUILD_FUZZERS OR NOT DUO_CLANGXX)
  message(STATUS "hardware_bridge fuzzer: skipped (DUO_BUILD_FUZZERS=${DUO_BUILD_FUZZERS}, clang++: ${DUO_CLANGXX})")
  return()
endif()

set(bridge_dir ${DUO_SOURCE_DIR}/hardware_bridge)
set(fuzz_out ${CMAKE_BINARY_DIR}/fuzz/fuzz_bridge_packet_parser)
set(fuzz_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_packet_parser.cpp
  ${bridge_dir}/src/crc.cpp
  ${bridge_dir}/src/protocol.cpp
  ${bridge_dir}/src/packet_parser.cpp)
file(GLOB fuzz_headers ${bridge_dir}/include/duo/hardware_bridge/*.hpp)
add_custom_command(
  OUTPUT ${fuzz_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/fuzz/corpus
  COMMAND ${DUO_CLANGXX} -std=c++20 -g -O1 -Wall -Wextra -Werror
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -I${bridge_dir}/include ${fuzz_sources} -o ${fuzz_out}
  DEPENDS ${fuzz_sources} ${fuzz_headers}
  COMMENT "clang libFuzzer build of the Protocol 2.0 parser"
  VERBATIM)
add_custom_target(fuzz_bridge_packet_parser ALL DEPENDS ${fuzz_out})

# ~20 s of fuzzing inside the suite; a crash leaves its input in build/fuzz/.
add_test(NAME hardware_bridge.fuzz_packet_parser
  COMMAND ${fuzz_out} -max_total_time=20 -seed=1 -print_final_stats=1
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/protocol.dict
          -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/ ${CMAKE_BINARY_DIR}/fuzz/corpus)
set_tests_properties(hardware_bridge.fuzz_packet_parser PROPERTIES TIMEOUT 90
                     LABELS "hardware_bridge;fuzz")
