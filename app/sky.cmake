# `starcal-cli sky` (app/cli_sky.cpp); cli_main.cpp dispatches to starcal::cli::runSkyCommand.
target_sources(starcal-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli_sky.cpp)
# Where defaultSkyCatalogPath() finds the bundled catalogue of this source tree.
target_compile_definitions(starcal-cli PRIVATE
  STARCAL_SKY_DEFAULT_CATALOG="${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv")
