# IMU noise from its own data (issue 25, docs/algorithm.md "IMU noise from its own data"): the
# streamed overlapping Allan variance, the five-term fit, the analysis of a static log and the
# verdict's noise check. Included by core/CMakeLists.txt; headers as "noise/<name>.h".
target_sources(starcal_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/allan.cpp ${CMAKE_CURRENT_LIST_DIR}/allan.h
  ${CMAKE_CURRENT_LIST_DIR}/noise_fit.cpp ${CMAKE_CURRENT_LIST_DIR}/noise_fit.h
  ${CMAKE_CURRENT_LIST_DIR}/imu_noise.cpp ${CMAKE_CURRENT_LIST_DIR}/imu_noise.h
  ${CMAKE_CURRENT_LIST_DIR}/noise_check.cpp ${CMAKE_CURRENT_LIST_DIR}/noise_check.h
)
