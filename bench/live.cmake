# Live-link benchmark (docs/live.md): 2,000 IMU frames/s + 10 star frames/s on UDP loopback.
add_test(NAME bench_live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_bench.sh ${PROJECT_BINARY_DIR})
set_tests_properties(bench_live PROPERTIES LABELS bench TIMEOUT 120)
