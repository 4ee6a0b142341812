# starcal-cli: the headless entry point.
add_executable(starcal-cli
  cli_main.cpp cli_args.h cli_commands.h cli_progress.h cli_scenario.h cli_observability.cpp cli_stars.cpp
  cli_import.cpp cli_import.h cli_noise.cpp
)
target_link_libraries(starcal-cli PRIVATE starcal_core starcal_flags)
# Commands developed separately add their sources to starcal-cli here.
include(${CMAKE_CURRENT_SOURCE_DIR}/sky.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/link.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/design.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/gui.cmake OPTIONAL)
