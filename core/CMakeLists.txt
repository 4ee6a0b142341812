# starcal_core: everything that computes. Plain C++20, Eigen, ERFA, nlohmann-json; no Qt.
# One folder a job (docs/README.md); headers are included with their folder ("pipeline/events.h"),
# core/ is the only include directory. Every source is listed here: a moved file fails the build.
add_library(starcal_core STATIC)
# core/: the models, the filter and what computes on them
target_sources(starcal_core PRIVATE
  alignment.cpp alignment.h attitude.cpp attitude.h chi2.cpp chi2.h design.cpp design.h earth.cpp earth.h engine.cpp engine.h
  imu_model.cpp imu_model.h
  error.h filter.cpp filter.h json_util.cpp json_util.h judge.cpp judge.h mechanization.cpp mechanization.h montecarlo.cpp
  montecarlo.h observability.cpp observability.h options.h output_file.cpp output_file.h plan.cpp plan.h random.cpp random.h run_result.cpp
  run_result.h scenario.cpp scenario.h simulator.cpp simulator.h star_source.h states.cpp states.h
  time_offset_search.cpp time_offset_search.h tracker_updates.cpp tracker_updates.h uncertainty_budget.cpp uncertainty_budget.h units.h verdict.cpp verdict.h
)
# sky/: the real sky: catalogues, IERS Bulletin A, ERFA observed places, visibility, pointing plans
target_sources(starcal_core PRIVATE
  sky/catalog.cpp sky/catalog.h sky/catalog_source.cpp sky/catalog_source.h sky/eop.cpp sky/eop.h
  sky/observe.cpp sky/observe.h sky/pointing.cpp sky/pointing.h sky/sky_clock.cpp sky/sky_clock.h sky/star_names.cpp sky/star_names.h
  sky/text_fields.h sky/visibility.cpp sky/visibility.h
)
# link/: the live-link frame protocol (docs/protocol.md): encoder, stream decoder, link health, URLs
target_sources(starcal_core PRIVATE
  link/link_codec.cpp link/link_codec.h link/link_crc.cpp link/link_crc.h link/link_decoder.cpp
  link/link_decoder.h link/link_health.cpp link/link_health.h link/link_protocol.h link/link_url.cpp
  link/link_url.h
)
# pipeline/: the one pipeline of every source (docs/live.md): events, the simulation, the engine feeder
target_sources(starcal_core PRIVATE
  pipeline/engine_feeder.cpp pipeline/engine_feeder.h pipeline/events.h pipeline/pipeline.cpp pipeline/pipeline.h
  pipeline/run_recorder.h
  pipeline/simulation_run.cpp pipeline/simulation_run.h pipeline/simulation_source.cpp
  pipeline/simulation_source.h
)
# receiver/: the receiver of a live link or a recording: the link session, its clocks, recordings
target_sources(starcal_core PRIVATE
  receiver/imu_sequencer.cpp receiver/imu_sequencer.h receiver/live_counters.cpp receiver/live_counters.h
  receiver/live_options.cpp receiver/live_options.h receiver/live_pipeline.cpp receiver/live_pipeline.h
  receiver/live_session.cpp receiver/live_session.h receiver/recording.cpp receiver/recording.h
  receiver/source_clocks.cpp receiver/source_clocks.h receiver/star_queue.cpp receiver/star_queue.h
  receiver/stream_clocks.cpp receiver/stream_clocks.h receiver/time_sync.cpp receiver/time_sync.h
)
# logs/: device logs (docs/formats.md, "Device logs"): readers and import
target_sources(starcal_core PRIVATE
  logs/log_reader.cpp logs/log_reader.h logs/imu_compensate.cpp logs/imu_compensate.h
)
# stars/: star references from the sky and identification of unidentified spots
target_sources(starcal_core PRIVATE
  stars/star_identifier.cpp stars/star_identifier.h stars/star_reference.cpp stars/star_reference.h
)
# guidance/: operator guidance: the procedure, step checks
target_sources(starcal_core PRIVATE
  guidance/guidance.cpp guidance/guidance.h guidance/guidance_observer.cpp guidance/guidance_observer.h
)
# noise/: the IMU's noise from its own data (docs/algorithm.md "IMU noise from its own data"): the
# streamed Allan variance, the five-term fit, the static log analysis, the verdict's noise check
# (a NoiseMonitor, observing the pipeline's events)
target_sources(starcal_core PRIVATE
  noise/allan.cpp noise/allan.h noise/imu_noise.cpp noise/imu_noise.h noise/noise_check.cpp noise/noise_check.h
  noise/noise_evidence.h noise/noise_fit.cpp noise/noise_fit.h noise/noise_observer.cpp noise/noise_observer.h
)
# simdevice/: the simulated device of starcal-simdevice, and its simulated motion table
target_sources(starcal_core PRIVATE
  simdevice/sim_device.cpp simdevice/sim_device.h simdevice/sim_table.cpp simdevice/sim_table.h
)
# table/: the motion table (docs/table.md): requests and readings, the ACUTROL-style codec, the
# driver's session, the scenario's table
target_sources(starcal_core PRIVATE
  table/acutrol_codec.cpp table/acutrol_codec.h table/table.cpp table/table.h table/table_config.cpp
  table/table_config.h table/table_session.cpp table/table_session.h
)
target_include_directories(starcal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE starcal_flags PkgConfig::ERFA)
# Where sky::resolveCatalogPath finds the bundled catalogue of the source tree this library was
# built from ("bundled" in a scenario, the sky-* presets). Only catalog_source.cpp uses it.
set_property(SOURCE sky/catalog_source.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STARCAL_BUNDLED_CATALOG="${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv")
