# starcal_core: everything that computes. Plain C++20, Eigen, ERFA, nlohmann-json; no Qt.
add_library(starcal_core STATIC
  alignment.cpp alignment.h
  attitude.cpp attitude.h
  earth.cpp earth.h
  engine.cpp engine.h
  filter.cpp filter.h
  mechanization.cpp mechanization.h
  montecarlo.cpp montecarlo.h
  observability.cpp observability.h
  error.h
  json_util.cpp json_util.h
  plan.cpp plan.h
  random.cpp random.h
  scenario.cpp scenario.h
  session.cpp session.h
  simulator.cpp simulator.h
  states.cpp states.h
  tracker_updates.cpp tracker_updates.h
  units.h
  verdict.cpp verdict.h
)
target_include_directories(starcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE starcal_flags PkgConfig::ERFA)
# Modules developed separately add their sources here.
include(${CMAKE_CURRENT_SOURCE_DIR}/sky/sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/link/sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/design.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/noise/sources.cmake)
