# Every test of StarCal, registered one way (starcal_add_test, cmake/starcal_test.cmake): Qt Test
# executables (one tst_<unit>.cpp each), the fuzz drivers, and the Python and shell end-to-end tests.
# Labels: unit, e2e, widget, fuzz, slow (CI's sanitizer stage leaves slow out), live.

# The models and the filter.
starcal_add_test(tst_attitude)
starcal_add_test(tst_plan)
starcal_add_test(tst_alignment)
starcal_add_test(tst_mechanization)
starcal_add_test(tst_filter)
starcal_add_test(tst_imu_model)
starcal_add_test(tst_tracker_updates)
starcal_add_test(tst_observability)
starcal_add_test(tst_observability_model)
starcal_add_test(tst_checkranking)
starcal_add_test(tst_design)
starcal_add_test(tst_scenario)
starcal_add_test(tst_options)
starcal_add_test(tst_verdict)
# The IMU noise from its own data (issue 25).
starcal_add_test(tst_noise)
starcal_add_test(tst_hostile)
starcal_add_test(tst_hostile2)
starcal_add_test(tst_uncertainty_budget)
starcal_add_test(tst_montecarlo LABELS unit slow)

# The real sky (core/sky) and `starcal-cli sky`. ERFA is linked directly: the tests use eraAtco13
# and friends as an independent oracle.
foreach(_t tst_sky_catalog tst_sky tst_sky_models tst_sky_source)
  starcal_add_test(${_t} DIR sky SOURCES sky_test_util.h LIBS PkgConfig::ERFA TIMEOUT 300)
endforeach()
starcal_add_test(tst_sky_cli DIR sky SOURCES sky_test_util.h LIBS PkgConfig::ERFA starcal_cli TIMEOUT 300)
starcal_add_test(tst_sky_montecarlo DIR sky SOURCES sky_test_util.h LIBS PkgConfig::ERFA LABELS unit slow
                 TIMEOUT 300)  # 90 simulated runs, about 10 s

# The live-link protocol (docs/protocol.md).
foreach(_t tst_link_codec tst_link_decoder tst_link_health tst_link_url)
  starcal_add_test(${_t} DIR link SOURCES link_test_util.h TIMEOUT 300)
endforeach()

# Live sessions, the receiver's parts, device logs and spots (docs/live.md).
foreach(_t tst_live_session tst_time_sync tst_guidance tst_sim_device tst_star_identifier tst_log_reader)
  starcal_add_test(${_t} DIR live TIMEOUT 300)
endforeach()
# 20 s in Release; 218 s and, on a busier machine, over 300 s under the sanitizers (2026-12-25).
starcal_add_test(tst_attitude_output DIR live TIMEOUT 900)
starcal_add_test(tst_live_parts DIR live TIMEOUT 120)
# `starcal-cli compensate` and the summary's imu_calibration (issue 27): two 1000 s calibrations from logs.
starcal_add_test(tst_compensate DIR live INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} TIMEOUT 300 DEPENDS starcal-cli)
# The time-offset state's NEES over 200 runs each with and without stars in the turns (issue 22): 0.6-1.4.
starcal_add_test(tst_time_offset_nees COMMAND $<TARGET_FILE:tst_attitude_output> timeOffsetNees LABELS slow TIMEOUT 900)
set_property(TEST tst_time_offset_nees APPEND PROPERTY ENVIRONMENT "STARCAL_MC_RUNS=200")
starcal_add_test(tst_live_e2e DIR live LABELS e2e TIMEOUT 300 DEPENDS starcal-live starcal-simdevice)
# An imperfect rig (attitude offset, plan jitter, late stars, a drifting IMU clock, drops and
# duplicates, its own seed) calibrates over UDP for four geometries.
starcal_add_test(tst_imperfect_rig DIR live SCRIPT imperfect_rig.py ARGS ${PROJECT_BINARY_DIR} LABELS e2e)
# A session written as logs by an independent script (its own rig, sky and truth) is imported and
# calibrated; the same rig with an attitude-output tracker (an attitude log in its own axes, frd).
starcal_add_test(tst_device_logs DIR live SCRIPT device_logs.py ARGS ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 LABELS e2e)
starcal_add_test(tst_device_logs_attitude DIR live SCRIPT device_logs.py
                 ARGS ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} --attitude LABELS e2e)
# The same logs read without their axis maps: FAIL naming them (issue 22, item 3).
starcal_add_test(tst_device_logs_no_axis_maps DIR live SCRIPT device_logs.py
                 ARGS ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} --attitude --no-axis-maps LABELS e2e)

# The motion table (docs/table.md): the ACUTROL-style codec, the driver's session, the simulated table.
foreach(_t tst_table_codec tst_table_session tst_sim_table)
  starcal_add_test(${_t} DIR table TIMEOUT 120)
endforeach()
# The table as starcal-simdevice --table-listen serves it, over a loopback socket (about 15 s).
starcal_add_test(tst_simtable_served DIR table SCRIPT simtable_served.py ARGS ${PROJECT_BINARY_DIR} LABELS e2e
                 TIMEOUT 120)

# starcal-cli end to end.
starcal_add_test(tst_cli LABELS e2e DEPENDS starcal-cli)
starcal_add_test(tst_hostile_cli LABELS e2e LIBS Qt6::Network TIMEOUT 900 DEPENDS starcal-cli starcal-simdevice)
if(TARGET starcal)
  add_dependencies(tst_hostile_cli starcal)  # its workbench case runs the scripted window
endif()
starcal_add_test(tst_cli_design LABELS e2e DEPENDS starcal-cli)
starcal_add_test(tst_cli_options LABELS e2e LIBS starcal_cli DEPENDS starcal-cli starcal-simdevice)

# Fuzz drivers (standalone with g++; LLVMFuzzerTestOneInput is there for libFuzzer): each replays
# its corpus in fuzz/corpus/<target>/ and mutates it for a bounded time (STARCAL_FUZZ_SECONDS,
# default 10 s). .ci/run runs them again under the sanitizers.
if(NOT DEFINED STARCAL_FUZZ_SECONDS)
  set(STARCAL_FUZZ_SECONDS 10)
endif()
set(_fuzz_targets scenario recording session logs table)
foreach(_i RANGE 0 4)
  list(GET _fuzz_targets ${_i} _name)
  math(EXPR _code "${_i} + 1")
  starcal_add_test(fuzz_${_name} DIR fuzz MAIN fuzz_inputs.cpp
                   DEFINES STARCAL_FUZZ_STANDALONE=1 STARCAL_FUZZ_TARGET=${_code}
                   ARGS --seconds ${STARCAL_FUZZ_SECONDS} --seed 1 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${_name}
                   LABELS unit fuzz TIMEOUT 300)
endforeach()
# The link decoder's fuzz target mutates generated frames.
starcal_add_test(fuzz_decoder DIR link SOURCES link_test_util.h DEFINES STARCAL_FUZZ_STANDALONE=1
                 ARGS --seconds ${STARCAL_FUZZ_SECONDS} --seed 1 LABELS unit fuzz TIMEOUT 120)
option(STARCAL_LINK_LIBFUZZER "Build fuzz_decoder_libfuzzer with -fsanitize=fuzzer (clang only)" OFF)
if(STARCAL_LINK_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STARCAL_LINK_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage feedback needs the decoder itself instrumented: in this (separate!) build tree the
  # whole core gets -fsanitize=fuzzer-no-link and the sanitizers, and so every consumer links the
  # sanitizer runtimes. A libFuzzer binary, not a test.
  target_compile_options(starcal_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(starcal_core INTERFACE -fsanitize=address,undefined)
  add_executable(fuzz_decoder_libfuzzer link/fuzz_decoder.cpp)
  target_compile_options(fuzz_decoder_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_decoder_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_decoder_libfuzzer PRIVATE starcal_core starcal_flags)
endif()

# The house stays walkable (issue 24): no include cycle among core's modules, no function over 120
# lines outside the scenario's key schema (a table of data).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
starcal_add_test(tst_include_cycles COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/include_cycles.py
                 ${PROJECT_SOURCE_DIR}/core TIMEOUT 60)
starcal_add_test(tst_function_lengths COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/function_lengths.py
                 --top 5 --max 120 --exempt core/scenario.cpp:declare ${PROJECT_SOURCE_DIR}/core
                 ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/widgets TIMEOUT 60)

# Install into a temporary prefix, move it, run from there.
if(TARGET starcal)
  set(_gui 1)
else()
  set(_gui 0)
endif()
starcal_add_test(tst_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/tst_install.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/tst_install_work ${_gui} TIMEOUT 300 SERIAL)

# The workbench (QTEST_MAIN, offscreen).
if(STARCAL_BUILD_GUI)
  foreach(_t tst_planeditor tst_guirun tst_guiexport tst_i18n tst_skyview tst_guiwhatif tst_designdialog
             tst_guinextbest tst_noisedialog tst_lessons tst_plotlegends
             tst_presentation)
    starcal_add_test(${_t} DIR gui LIBS starcal_gui starcal_widgets LABELS widget TIMEOUT 300)
  endforeach()
  # The certificate of a live session (issue 22): a simulated device on a TCP loopback.
  starcal_add_test(tst_guicertificate DIR gui LIBS starcal_gui starcal_widgets Qt6::Network LABELS widget TIMEOUT 300)
  # The scripted replay's certificate (issue 22, item 4) runs the starcal binary.
  starcal_add_test(tst_guireplayplan DIR gui LIBS starcal_gui starcal_widgets LABELS widget TIMEOUT 300
                   DEPENDS starcal)
  # Live calibration in the workbench: replay, UDP loopback, link settings.
  starcal_add_test(tst_guilive DIR gui LIBS starcal_gui starcal_widgets Qt6::Network LABELS widget live TIMEOUT 120)
  # The main job prints nothing alarming: runs scripts/setup.sh's "run" commands.
  starcal_add_test(tst_mainjob DIR gui LIBS starcal_widgets Qt6::Widgets LABELS widget e2e TIMEOUT 300
                   DEPENDS starcal starcal-cli)
  starcal_add_test(tst_uithrottle DIR gui LIBS starcal_widgets LABELS widget TIMEOUT 60)
  # The session judged once (issue 24): live, replay, calibrate, run and the workbench, field by field.
  starcal_add_test(tst_guijudge DIR gui LIBS starcal_gui starcal_widgets starcal_cli LABELS widget live e2e TIMEOUT 300
                   DEPENDS starcal-cli starcal-simdevice)
endif()
