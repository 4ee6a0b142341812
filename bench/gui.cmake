# GUI benchmark: event-loop stall during a full-speed paper-plan run, replot times with the full
# history. Included from bench/CMakeLists.txt; run with `ctest -L bench -V`.
if(NOT STARCAL_BUILD_GUI OR NOT TARGET Qt6::Widgets)
  return()
endif()
add_executable(bench_gui ${CMAKE_CURRENT_SOURCE_DIR}/bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE starcal_gui starcal_widgets starcal_core starcal_flags Qt6::Test)
add_test(NAME bench_gui COMMAND bench_gui)
set_tests_properties(bench_gui PROPERTIES LABELS bench TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
