# Live-link frame protocol v1 (docs/protocol.md): encoder, stream decoder, link health, URLs.
# Included by core/CMakeLists.txt; plain C++20, no Qt.
target_sources(starcal_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/link_codec.cpp ${CMAKE_CURRENT_LIST_DIR}/link_codec.h
  ${CMAKE_CURRENT_LIST_DIR}/link_crc.cpp ${CMAKE_CURRENT_LIST_DIR}/link_crc.h
  ${CMAKE_CURRENT_LIST_DIR}/link_decoder.cpp ${CMAKE_CURRENT_LIST_DIR}/link_decoder.h
  ${CMAKE_CURRENT_LIST_DIR}/link_health.cpp ${CMAKE_CURRENT_LIST_DIR}/link_health.h
  ${CMAKE_CURRENT_LIST_DIR}/link_protocol.h
  ${CMAKE_CURRENT_LIST_DIR}/link_url.cpp ${CMAKE_CURRENT_LIST_DIR}/link_url.h
)
target_include_directories(starcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/link)
include(${CMAKE_CURRENT_LIST_DIR}/../live/sources.cmake OPTIONAL)
