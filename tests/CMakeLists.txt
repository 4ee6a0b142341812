# Qt Test executables, one tst_<unit>.cpp each, run by CTest.
# starcal_add_test(<name> LABELS <labels...> [SOURCES extra.cpp] [LIBS extra-targets] [GUI])
function(starcal_add_test name)
  cmake_parse_arguments(T "GUI" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${T_SOURCES})
  target_link_libraries(${name} PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core ${T_LIBS})
  target_compile_definitions(${name} PRIVATE STARCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

starcal_add_test(tst_attitude LABELS unit)
starcal_add_test(tst_plan LABELS unit)

include(${CMAKE_CURRENT_SOURCE_DIR}/sky/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/link/tests.cmake OPTIONAL)
starcal_add_test(tst_mechanization LABELS unit)
include(${CMAKE_CURRENT_SOURCE_DIR}/gui/tests.cmake OPTIONAL)
starcal_add_test(tst_filter LABELS unit)
starcal_add_test(tst_observability LABELS unit)
