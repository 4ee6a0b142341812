# Live-session tests (docs/live.md). Included from tests/link/tests.cmake.
set(STARCAL_LIVE_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
foreach(t tst_live_session tst_live_e2e tst_time_sync tst_guidance tst_sim_device tst_attitude_output)
  add_executable(${t} ${STARCAL_LIVE_TEST_DIR}/${t}.cpp)
  target_link_libraries(${t} PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core)
  target_compile_definitions(${t} PRIVATE STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${t} COMMAND ${t})
endforeach()
set_tests_properties(tst_live_session PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(tst_time_sync PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(tst_guidance PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(tst_sim_device PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(tst_attitude_output PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set_tests_properties(tst_live_e2e PROPERTIES LABELS "e2e" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The time-offset state's NEES over 200 runs each with and without stars in the turns (issue 22): 0.6-1.4.
add_test(NAME tst_time_offset_nees COMMAND tst_attitude_output timeOffsetNees)
set_tests_properties(tst_time_offset_nees PROPERTIES LABELS "slow" TIMEOUT 900
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;STARCAL_MC_RUNS=200")
add_dependencies(tst_live_e2e starcal-live starcal-simdevice)
# An imperfect rig (attitude offset, plan jitter, late stars, a drifting IMU clock, drops and
# duplicates, its own seed) calibrates over UDP for four geometries (tests/live/imperfect_rig.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME tst_imperfect_rig COMMAND ${Python3_EXECUTABLE} ${STARCAL_LIVE_TEST_DIR}/imperfect_rig.py ${PROJECT_BINARY_DIR})
  set_tests_properties(tst_imperfect_rig PROPERTIES LABELS "e2e" TIMEOUT 600)
endif()
# Device logs and unidentified spots (issue 11, items 1 and 2).
foreach(t tst_star_identifier tst_log_reader)
  add_executable(${t} ${STARCAL_LIVE_TEST_DIR}/${t}.cpp)
  target_link_libraries(${t} PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core)
  target_compile_definitions(${t} PRIVATE STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS "unit" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
# A session written as logs by an independent script (its own rig, sky and truth) is imported and
# calibrated (tests/live/device_logs.py).
if(Python3_Interpreter_FOUND)
  add_test(NAME tst_device_logs COMMAND ${Python3_EXECUTABLE} ${STARCAL_LIVE_TEST_DIR}/device_logs.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(tst_device_logs PROPERTIES LABELS "e2e" TIMEOUT 600)
  # The same rig with an attitude-output tracker: an attitude log in the tracker's own axes (frd).
  add_test(NAME tst_device_logs_attitude COMMAND ${Python3_EXECUTABLE} ${STARCAL_LIVE_TEST_DIR}/device_logs.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} --attitude)
  set_tests_properties(tst_device_logs_attitude PROPERTIES LABELS "e2e" TIMEOUT 600)
  # The same logs read without their axis maps: FAIL naming them (issue 22, item 3).
  add_test(NAME tst_device_logs_no_axis_maps COMMAND ${Python3_EXECUTABLE} ${STARCAL_LIVE_TEST_DIR}/device_logs.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} --attitude --no-axis-maps)
  set_tests_properties(tst_device_logs_no_axis_maps PROPERTIES LABELS "e2e" TIMEOUT 600)
endif()
# The parts of LiveSession on their own (issue 13): IMU sequencer, source clocks, stream clocks, star queue.
add_executable(tst_live_parts ${STARCAL_LIVE_TEST_DIR}/tst_live_parts.cpp)
target_link_libraries(tst_live_parts PRIVATE starcal_core starcal_flags Qt6::Test Qt6::Core)
add_test(NAME tst_live_parts COMMAND tst_live_parts)
set_tests_properties(tst_live_parts PROPERTIES LABELS "unit" TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
