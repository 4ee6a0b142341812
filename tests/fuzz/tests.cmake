# Fuzz targets of the parsers (tests/fuzz/fuzz_inputs.cpp): scenario and plan JSON, recordings,
# the live session fed with frames, the device-log readers and their import. Standalone drivers (g++): CTest replays the corpus and
# mutates it for a bounded time; .ci/run runs them again under the sanitizers.
set(_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
set(_fuzz_targets scenario recording session logs)
foreach(_i RANGE 0 3)
  list(GET _fuzz_targets ${_i} _name)
  math(EXPR _code "${_i} + 1")
  add_executable(fuzz_${_name} ${_fuzz_dir}/fuzz_inputs.cpp)
  target_compile_definitions(fuzz_${_name} PRIVATE STARCAL_FUZZ_STANDALONE=1 STARCAL_FUZZ_TARGET=${_code})
  target_link_libraries(fuzz_${_name} PRIVATE starcal_core starcal_flags)
  set_target_properties(fuzz_${_name} PROPERTIES AUTOMOC OFF)
  set(_secs 10)
  if(DEFINED STARCAL_FUZZ_SECONDS)
    set(_secs ${STARCAL_FUZZ_SECONDS})
  endif()
  add_test(NAME fuzz_${_name} COMMAND fuzz_${_name} --seconds ${_secs} --seed 1 ${_fuzz_dir}/corpus/${_name})
  set_tests_properties(fuzz_${_name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)
endforeach()
