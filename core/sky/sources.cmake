# Real-sky module: star catalogues, IERS Bulletin A, ERFA observed places, visibility.
# Included by core/CMakeLists.txt; headers are included as "sky/<name>.h" (core/ is already public).
target_sources(starcal_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/catalog.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/eop.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/eop.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/observe.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/observe.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/visibility.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sky/visibility.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sky/text_fields.h
)
