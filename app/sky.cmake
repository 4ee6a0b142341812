# `starcal-cli sky` (app/cli_sky.cpp) as a small library, so the CLI and its tests link the same
# object code; cli_main.cpp dispatches to starcal::cli::runSkyCommand.
add_library(starcal_cli_sky STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cli_sky.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli_sky.h
  ${CMAKE_CURRENT_SOURCE_DIR}/cli_sky_options.h)
target_include_directories(starcal_cli_sky PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_cli_sky PUBLIC starcal_core PRIVATE starcal_flags)
# Where defaultSkyCatalogPath() finds the bundled catalogue of this source tree.
target_compile_definitions(starcal_cli_sky PRIVATE
  STARCAL_SKY_DEFAULT_CATALOG="${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv")
target_link_libraries(starcal-cli PRIVATE starcal_cli_sky)
