# Benchmarks: label "bench", excluded from the default test run (.ci/run and the README run
# `ctest -LE bench`). Run them with `ctest -L bench -V` (scripts/setup.sh bench). Registered like
# every test (starcal_add_test, cmake/starcal_test.cmake).
starcal_add_test(bench_engine LABELS bench TIMEOUT 900)
# Issue 14's run and prediction targets: ratios to the code of the day the issue was filed (builds
# that commit's core in a temporary worktree; needs the git history).
starcal_add_test(bench_speed_ratio COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_ratio.sh LABELS bench TIMEOUT 3600)
# Lost-in-space identification speed (issue 11): <= 50 ms per frame.
starcal_add_test(bench_identify LABELS bench TIMEOUT 600)
# The recording's corruption scan on crafted 4 and 32 MB bodies (issue 23, item 7): linear.
starcal_add_test(bench_recording_scan LABELS bench TIMEOUT 600)
# Decode throughput of the link decoder.
starcal_add_test(bench_link_decoder INCLUDES ${PROJECT_SOURCE_DIR}/tests/link LABELS bench TIMEOUT 300)
# Live-link benchmark (docs/live.md): 2,000 IMU frames/s + 10 star frames/s on UDP loopback.
starcal_add_test(bench_live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_bench.sh ${PROJECT_BINARY_DIR} LABELS bench
                 TIMEOUT 120)
# GUI benchmark: event-loop stall during a full-speed paper-plan run, replot times with the full
# history.
if(STARCAL_BUILD_GUI)
  starcal_add_test(bench_gui LIBS starcal_gui starcal_widgets LABELS bench TIMEOUT 600)
endif()
# IMU noise (issue 25): an 8 h, 200 Hz static log read and analysed by `starcal-cli noise` in at
# most 10 s on one core and 300 MB, each term recovered (noise_bench.sh); the verdict's noise check
# and the NEES with the fitted scenario over 100 runs (noise_nees.sh). noise_log writes the logs.
add_executable(noise_log noise_log.cpp)
target_link_libraries(noise_log PRIVATE starcal_core starcal_flags)
starcal_add_test(bench_noise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/noise_bench.sh ${PROJECT_BINARY_DIR}
                 LABELS bench TIMEOUT 900)
starcal_add_test(bench_noise_nees COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/noise_nees.sh ${PROJECT_BINARY_DIR}
                 LABELS bench TIMEOUT 1800)
# NEES of receiver sessions (SimDevice -> LivePipeline, alignment from the data) against the
# uncertainty budget's twin Monte Carlo of the same plan: bench_receiver_nees [runs] [short|group1]
# [fixed|drawn]; fails when a receiver NEES is above the 95 % band.
starcal_add_test(bench_receiver_nees INCLUDES ${PROJECT_SOURCE_DIR}/tests ARGS 50 short fixed LABELS bench TIMEOUT 1800)
