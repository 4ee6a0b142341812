# starcal-cli design (issue 14): the plan optimizer's command.
target_sources(starcal-cli PRIVATE ${CMAKE_CURRENT_LIST_DIR}/cli_design.cpp)
