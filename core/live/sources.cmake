# Live sessions (docs/live.md): data-source interface, LiveSession, engine feeder, guidance,
# recordings, the simulated device. Included from core/link/sources.cmake; plain C++20, no Qt.
target_sources(starcal_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/guidance.cpp ${CMAKE_CURRENT_LIST_DIR}/guidance.h
  ${CMAKE_CURRENT_LIST_DIR}/imu_sequencer.cpp ${CMAKE_CURRENT_LIST_DIR}/imu_sequencer.h
  ${CMAKE_CURRENT_LIST_DIR}/live_counters.cpp ${CMAKE_CURRENT_LIST_DIR}/live_counters.h
  ${CMAKE_CURRENT_LIST_DIR}/live_events.h
  ${CMAKE_CURRENT_LIST_DIR}/live_feeder.cpp ${CMAKE_CURRENT_LIST_DIR}/live_feeder.h
  ${CMAKE_CURRENT_LIST_DIR}/live_options.cpp ${CMAKE_CURRENT_LIST_DIR}/live_options.h
  ${CMAKE_CURRENT_LIST_DIR}/live_pipeline.cpp ${CMAKE_CURRENT_LIST_DIR}/live_pipeline.h
  ${CMAKE_CURRENT_LIST_DIR}/live_session.cpp ${CMAKE_CURRENT_LIST_DIR}/live_session.h
  ${CMAKE_CURRENT_LIST_DIR}/log_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/log_reader.h
  ${CMAKE_CURRENT_LIST_DIR}/star_identifier.cpp ${CMAKE_CURRENT_LIST_DIR}/star_identifier.h
  ${CMAKE_CURRENT_LIST_DIR}/recording.cpp ${CMAKE_CURRENT_LIST_DIR}/recording.h
  ${CMAKE_CURRENT_LIST_DIR}/sim_device.cpp ${CMAKE_CURRENT_LIST_DIR}/sim_device.h
  ${CMAKE_CURRENT_LIST_DIR}/source_clocks.cpp ${CMAKE_CURRENT_LIST_DIR}/source_clocks.h
  ${CMAKE_CURRENT_LIST_DIR}/simulation_source.cpp ${CMAKE_CURRENT_LIST_DIR}/simulation_source.h
  ${CMAKE_CURRENT_LIST_DIR}/stream_clocks.cpp ${CMAKE_CURRENT_LIST_DIR}/stream_clocks.h
  ${CMAKE_CURRENT_LIST_DIR}/star_queue.cpp ${CMAKE_CURRENT_LIST_DIR}/star_queue.h
  ${CMAKE_CURRENT_LIST_DIR}/star_reference.cpp ${CMAKE_CURRENT_LIST_DIR}/star_reference.h
  ${CMAKE_CURRENT_LIST_DIR}/time_sync.cpp ${CMAKE_CURRENT_LIST_DIR}/time_sync.h
)
target_include_directories(starcal_core PUBLIC ${CMAKE_CURRENT_LIST_DIR})
