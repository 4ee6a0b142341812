# starcal-cli: the headless entry point.
add_executable(starcal-cli
  cli_main.cpp
)
target_link_libraries(starcal-cli PRIVATE starcal_core starcal_flags)
