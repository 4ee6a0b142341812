# Benchmarks: separate executables, labelled "bench", excluded from the default test run
# (.ci/run and the README run `ctest -LE bench`). Run them with `ctest -L bench -V`.
include(${CMAKE_CURRENT_SOURCE_DIR}/gui.cmake OPTIONAL)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE starcal_core starcal_flags)
add_test(NAME bench_engine COMMAND bench_engine)
set_tests_properties(bench_engine PROPERTIES LABELS bench TIMEOUT 900)
# Issue 14's run and prediction targets: ratios to the code of the day the issue was filed (builds
# that commit's core in a temporary worktree; needs the git history).
add_test(NAME bench_speed_ratio COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_ratio.sh)
set_tests_properties(bench_speed_ratio PROPERTIES LABELS bench TIMEOUT 3600)
include(${CMAKE_CURRENT_SOURCE_DIR}/live.cmake OPTIONAL)
# Lost-in-space identification speed (issue 11): <= 50 ms per frame.
add_executable(bench_identify bench_identify.cpp)
target_link_libraries(bench_identify PRIVATE starcal_core starcal_flags)
add_test(NAME bench_identify COMMAND bench_identify)
set_tests_properties(bench_identify PROPERTIES LABELS bench TIMEOUT 600)
# IMU noise (issue 25): an 8 h, 200 Hz static log read and analysed by `starcal-cli noise` in at
# most 10 s on one core and 300 MB, each term recovered (bench/noise_bench.sh); the verdict's noise
# check and the NEES with the fitted scenario over 100 runs (bench/noise_nees.sh).
add_executable(noise_log noise_log.cpp)
target_link_libraries(noise_log PRIVATE starcal_core starcal_flags)
add_test(NAME bench_noise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/noise_bench.sh ${PROJECT_BINARY_DIR})
set_tests_properties(bench_noise PROPERTIES LABELS bench TIMEOUT 900)
add_test(NAME bench_noise_nees COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/noise_nees.sh ${PROJECT_BINARY_DIR})
set_tests_properties(bench_noise_nees PROPERTIES LABELS bench TIMEOUT 1800)
