# Real-sky module: star catalogues, IERS Bulletin A, ERFA observed places, visibility, the
# catalogue star source of the simulator and pointing plans.
# Included by core/CMakeLists.txt; headers are included as "sky/<name>.h" (core/ is already public).
target_sources(starcal_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog_source.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog_source.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/eop.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/eop.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/observe.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/observe.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/pointing.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/pointing.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/visibility.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/visibility.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/star_names.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/star_names.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/text_fields.h
)
# Where sky::resolveCatalogPath finds the bundled catalogue of the source tree this library was
# built from ("bundled" in a scenario, the sky-* presets). Only catalog_source.cpp uses it.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog_source.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STARCAL_BUNDLED_CATALOG="${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv")
