# Benchmarks: separate executables, labelled "bench", excluded from the default test run
# (.ci/run and the README run `ctest -LE bench`). Run them with `ctest -L bench -V`.
include(${CMAKE_CURRENT_SOURCE_DIR}/gui.cmake OPTIONAL)
