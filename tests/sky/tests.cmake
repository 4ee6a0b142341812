# Tests of the real-sky module (core/sky) and `starcal-cli sky` (app/cli_sky.cpp).
# Included by tests/CMakeLists.txt; written out here because starcal_add_test expects tests/<name>.cpp.
# ERFA is linked directly: the tests use eraAtco13 and friends as an independent oracle.
set(_sky_dir ${CMAKE_CURRENT_SOURCE_DIR}/sky)
foreach(_t tst_sky_catalog tst_sky tst_sky_models tst_sky_cli tst_sky_source tst_sky_montecarlo)
  if(NOT EXISTS ${_sky_dir}/${_t}.cpp)
    continue()
  endif()
  add_executable(${_t} ${_sky_dir}/${_t}.cpp ${_sky_dir}/sky_test_util.h)
  if(_t STREQUAL "tst_sky_cli")
    target_link_libraries(${_t} PRIVATE starcal_cli_sky)
  endif()
  target_include_directories(${_t} PRIVATE ${_sky_dir} ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(${_t} PRIVATE starcal_core starcal_flags PkgConfig::ERFA Qt6::Test Qt6::Core)
  target_compile_definitions(${_t} PRIVATE STARCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${_t} COMMAND ${_t})
  set(_labels unit)
  if(_t STREQUAL "tst_sky_montecarlo")
    set(_labels unit slow)  # 90 simulated runs, about 10 s
  endif()
  set_tests_properties(${_t} PROPERTIES LABELS "${_labels}" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
