# Live-link protocol tests (docs/protocol.md). Included by tests/CMakeLists.txt.
set(STARCAL_LINK_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})

# starcal_link_test(<name> <labels> [TIMEOUT s]): one Qt Test executable per tst_link_*.cpp.
function(starcal_link_test name labels)
  cmake_parse_arguments(T "" "TIMEOUT" "" ${ARGN})
  add_executable(${name} ${STARCAL_LINK_TEST_DIR}/${name}.cpp ${STARCAL_LINK_TEST_DIR}/link_test_util.h)
  target_link_libraries(${name} PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

starcal_link_test(tst_link_codec "unit")
starcal_link_test(tst_link_decoder "unit")
starcal_link_test(tst_link_health "unit")
starcal_link_test(tst_link_url "unit")

# Fuzz target. fuzz_decoder.cpp defines LLVMFuzzerTestOneInput; built with g++ it also gets
# a standalone driver (main) that mutates generated frames for --seconds N, so CI can run it
# without clang. With clang, -DSTARCAL_LINK_LIBFUZZER=ON adds the real libFuzzer binary.
add_executable(fuzz_decoder ${STARCAL_LINK_TEST_DIR}/fuzz_decoder.cpp ${STARCAL_LINK_TEST_DIR}/link_test_util.h)
target_compile_definitions(fuzz_decoder PRIVATE STARCAL_FUZZ_STANDALONE=1)
target_link_libraries(fuzz_decoder PRIVATE starcal_core starcal_flags)
add_test(NAME fuzz_decoder COMMAND fuzz_decoder --seconds 10 --seed 1)
set_tests_properties(fuzz_decoder PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)

option(STARCAL_LINK_LIBFUZZER "Build fuzz_decoder_libfuzzer with -fsanitize=fuzzer (clang only)" OFF)
if(STARCAL_LINK_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STARCAL_LINK_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage feedback needs the decoder itself instrumented: in this (separate!) build tree
  # the whole core gets -fsanitize=fuzzer-no-link and the sanitizers, and so every consumer
  # links the sanitizer runtimes.
  target_compile_options(starcal_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(starcal_core INTERFACE -fsanitize=address,undefined)
  add_executable(fuzz_decoder_libfuzzer ${STARCAL_LINK_TEST_DIR}/fuzz_decoder.cpp)
  target_compile_options(fuzz_decoder_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_decoder_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_decoder_libfuzzer PRIVATE starcal_core starcal_flags)
endif()

# Decode throughput (label bench: excluded from `ctest -LE bench`).
add_executable(bench_link_decoder ${STARCAL_LINK_TEST_DIR}/bench_link_decoder.cpp)
target_link_libraries(bench_link_decoder PRIVATE starcal_core starcal_flags)
add_test(NAME bench_link_decoder COMMAND bench_link_decoder)
set_tests_properties(bench_link_decoder PROPERTIES LABELS "bench" TIMEOUT 300)
include(${CMAKE_CURRENT_LIST_DIR}/../live/tests.cmake OPTIONAL)
