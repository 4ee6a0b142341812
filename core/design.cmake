# Plan design and next-best-maneuver guidance (core/design.h, issue 14).
target_sources(starcal_core PRIVATE ${CMAKE_CURRENT_LIST_DIR}/design.cpp ${CMAKE_CURRENT_LIST_DIR}/design.h)
