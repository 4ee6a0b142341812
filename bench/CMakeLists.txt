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
# The recording's corruption scan on crafted 4 and 32 MB bodies (issue 23, item 7): linear.
add_executable(bench_recording_scan bench_recording_scan.cpp)
target_link_libraries(bench_recording_scan PRIVATE starcal_core starcal_flags)
add_test(NAME bench_recording_scan COMMAND bench_recording_scan)
set_tests_properties(bench_recording_scan PROPERTIES LABELS bench TIMEOUT 600)
