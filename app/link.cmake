# Live sessions (docs/live.md): transports, `starcal-cli live|replay`, starcal-live, starcal-simdevice.
# Included by app/CMakeLists.txt.
add_library(starcal_live_transport STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/live/transports.cpp ${CMAKE_CURRENT_SOURCE_DIR}/live/transports.h
  ${CMAKE_CURRENT_SOURCE_DIR}/live/live_link.cpp ${CMAKE_CURRENT_SOURCE_DIR}/live/live_link.h
  ${CMAKE_CURRENT_SOURCE_DIR}/live/cli_live.cpp ${CMAKE_CURRENT_SOURCE_DIR}/live/cli_live.h)
target_include_directories(starcal_live_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/live)
target_link_libraries(starcal_live_transport
  PUBLIC starcal_core Qt6::Core Qt6::Network Qt6::SerialPort PRIVATE starcal_flags)
set_target_properties(starcal_live_transport PROPERTIES AUTOMOC OFF)

# starcal-cli dispatches `live` and `replay` to runLiveCommand / runReplayCommand.
target_link_libraries(starcal-cli PRIVATE starcal_live_transport)

# The same two commands on their own (tests use it until starcal-cli dispatches them).
add_executable(starcal-live ${CMAKE_CURRENT_SOURCE_DIR}/live/live_cli_main.cpp)
target_link_libraries(starcal-live PRIVATE starcal_live_transport starcal_flags)
set_target_properties(starcal-live PROPERTIES AUTOMOC OFF)

add_executable(starcal-simdevice ${CMAKE_CURRENT_SOURCE_DIR}/live/simdevice_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/live/simdevice_options.h)
target_link_libraries(starcal-simdevice PRIVATE starcal_core starcal_flags util)
set_target_properties(starcal-simdevice PROPERTIES AUTOMOC OFF)
