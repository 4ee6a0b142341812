# The workbench GUI: starcal_gui (main window, controllers, exports; a library so tests and the
# benchmark link it) and the executable `starcal`. Included from app/CMakeLists.txt.
if(NOT STARCAL_BUILD_GUI)
  return()
endif()

set(_gui ${CMAKE_CURRENT_SOURCE_DIR}/gui)
add_library(starcal_gui STATIC
  ${_gui}/designdialog.cpp ${_gui}/designdialog.h
  ${_gui}/exports.cpp ${_gui}/exports.h
  ${_gui}/i18n.cpp ${_gui}/i18n.h
  ${_gui}/sessioncontroller.cpp ${_gui}/sessioncontroller.h
  ${_gui}/livepanels.cpp ${_gui}/livepanels.h
  ${_gui}/mainwindow.cpp ${_gui}/mainwindow.h ${_gui}/mainwindow_live.cpp
  ${_gui}/montecarlowindow.cpp ${_gui}/montecarlowindow.h
  ${_gui}/noisedialog.cpp ${_gui}/noisedialog.h
  ${_gui}/observabilitycontroller.cpp ${_gui}/observabilitycontroller.h
  ${_gui}/panels.cpp ${_gui}/panels.h
  ${_gui}/skypanel.cpp ${_gui}/skypanel.h
)
set_target_properties(starcal_gui PROPERTIES AUTOMOC ON)
target_include_directories(starcal_gui PUBLIC ${_gui})
target_link_libraries(starcal_gui PUBLIC starcal_widgets starcal_core starcal_live_transport Qt6::Widgets Qt6::PrintSupport Qt6::Svg
                      PRIVATE starcal_flags)

# analyzeObservability() is linked only when the core has its implementation.
get_target_property(_core_sources starcal_core SOURCES)
list(FILTER _core_sources INCLUDE REGEX "observability\\.cpp$")
if(_core_sources)
  target_compile_definitions(starcal_gui PRIVATE STARCAL_HAVE_OBSERVABILITY=1)
else()
  message(STATUS "StarCal GUI: core/observability.cpp not in starcal_core yet; the observability panel is disabled")
endif()

# Translations: resources/i18n/starcal_<lang>.ts compiled by lrelease into :/i18n/*.qm.
# Refresh the .ts files from the sources with:  cmake --build <dir> --target starcal_lupdate
set(_ts ${PROJECT_SOURCE_DIR}/resources/i18n/starcal_en.ts ${PROJECT_SOURCE_DIR}/resources/i18n/starcal_zh_CN.ts)
qt_add_lrelease(starcal_gui TS_FILES ${_ts} QM_FILES_OUTPUT_VARIABLE _qm)
qt_add_resources(starcal_gui starcal_i18n PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${_qm})
add_custom_target(starcal_lupdate
  COMMAND Qt6::lupdate -no-obsolete -locations none ${PROJECT_SOURCE_DIR}/widgets ${_gui} -ts ${_ts}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating resources/i18n/*.ts from widgets/ and app/gui/"
  VERBATIM)

add_executable(starcal ${_gui}/gui_main.cpp)
target_link_libraries(starcal PRIVATE starcal_gui starcal_flags)
target_compile_definitions(starcal PRIVATE STARCAL_VERSION="${PROJECT_VERSION}")

# The certificate names the software version and the git commit this build was configured from
# (a "-dirty" suffix when the tree had changes; "" outside a git checkout). Only exports.cpp uses them.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE _starcal_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_property(SOURCE ${_gui}/exports.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             STARCAL_VERSION="${PROJECT_VERSION}" STARCAL_GIT_COMMIT="${_starcal_commit}")
