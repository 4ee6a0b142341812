# The programs: starcal-cli (app/cli/), the live-link transports and starcal-simdevice (app/live/),
# the workbench `starcal` (app/gui/). Every source is listed here: a moved file fails the build.
# Headers outside their own folder are included with it ("cli/cli_args.h", "live/transports.h").

# Transports (UDP, TCP, serial) and the live link that hands their bytes to the core's receiver.
add_library(starcal_live_transport STATIC
  live/transports.cpp live/transports.h
  live/live_link.cpp live/live_link.h
)
target_include_directories(starcal_live_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_live_transport
  PUBLIC starcal_core Qt6::Core Qt6::Network Qt6::SerialPort PRIVATE starcal_flags)
set_target_properties(starcal_live_transport PROPERTIES AUTOMOC OFF)

# The CLI's commands as a library, so that starcal-cli, starcal-live and the tests link the same
# object code.
add_library(starcal_cli STATIC
  cli/cli_args.h cli/cli_commands.h cli/cli_exit.h cli/cli_options.h cli/cli_progress.h cli/cli_scenario.h
  cli/cli_compensate.cpp
  cli/cli_design.cpp
  cli/cli_import.cpp cli/cli_import.h
  cli/cli_live.cpp cli/cli_live.h
  cli/cli_noise.cpp
  cli/cli_observability.cpp
  cli/cli_sky.cpp cli/cli_sky.h cli/cli_sky_options.h
  cli/cli_stars.cpp
)
target_include_directories(starcal_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_cli PUBLIC starcal_core starcal_live_transport PRIVATE starcal_flags)
set_target_properties(starcal_cli PROPERTIES AUTOMOC OFF)
# Where defaultSkyCatalogPath() finds the bundled catalogue of this source tree.
set_property(SOURCE cli/cli_sky.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STARCAL_SKY_DEFAULT_CATALOG="${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv")

# starcal-cli: the headless entry point.
add_executable(starcal-cli cli/cli_main.cpp)
target_link_libraries(starcal-cli PRIVATE starcal_cli starcal_flags)
set_target_properties(starcal-cli PROPERTIES AUTOMOC OFF)

# `live` and `replay` on their own (starcal-live; tests use it).
add_executable(starcal-live cli/live_cli_main.cpp)
target_link_libraries(starcal-live PRIVATE starcal_cli starcal_flags)
set_target_properties(starcal-live PROPERTIES AUTOMOC OFF)

# The simulated device.
add_executable(starcal-simdevice live/simdevice_main.cpp live/simdevice_options.h)
target_include_directories(starcal-simdevice PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal-simdevice PRIVATE starcal_core starcal_flags util)
set_target_properties(starcal-simdevice PROPERTIES AUTOMOC OFF)

if(NOT STARCAL_BUILD_GUI)
  return()
endif()

# The workbench GUI: starcal_gui (main window, controllers, exports; a library so tests and the
# benchmark link it) and the executable `starcal`.
add_library(starcal_gui STATIC
  gui/designdialog.cpp gui/designdialog.h
  gui/exports.cpp gui/exports.h
  gui/i18n.cpp gui/i18n.h
  gui/lessons.cpp gui/lessons.h
  gui/sessioncontroller.cpp gui/sessioncontroller.h
  gui/livepanels.cpp gui/livepanels.h
  gui/mainwindow.cpp gui/mainwindow.h gui/mainwindow_live.cpp gui/mainwindow_lessons.cpp
  gui/montecarlowindow.cpp gui/montecarlowindow.h
  gui/noisedialog.cpp gui/noisedialog.h
  gui/observabilitycontroller.cpp gui/observabilitycontroller.h
  gui/panels.cpp gui/panels.h
  gui/skypanel.cpp gui/skypanel.h
)
set_target_properties(starcal_gui PROPERTIES AUTOMOC ON)
target_include_directories(starcal_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_gui PUBLIC starcal_widgets starcal_core starcal_live_transport starcal_cli
                      Qt6::Widgets Qt6::PrintSupport Qt6::Svg PRIVATE starcal_flags)

# Translations: resources/i18n/starcal_<lang>.ts compiled by lrelease into :/i18n/*.qm.
# Refresh the .ts files from the sources with:  cmake --build <dir> --target starcal_lupdate
set(_ts ${PROJECT_SOURCE_DIR}/resources/i18n/starcal_en.ts ${PROJECT_SOURCE_DIR}/resources/i18n/starcal_zh_CN.ts)
qt_add_lrelease(starcal_gui TS_FILES ${_ts} QM_FILES_OUTPUT_VARIABLE _qm)
qt_add_resources(starcal_gui starcal_i18n PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${_qm})
add_custom_target(starcal_lupdate
  COMMAND Qt6::lupdate -no-obsolete -locations none ${PROJECT_SOURCE_DIR}/widgets ${CMAKE_CURRENT_SOURCE_DIR}/gui
          -ts ${_ts}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating resources/i18n/*.ts from widgets/ and app/gui/"
  VERBATIM)

add_executable(starcal gui/gui_main.cpp gui/gui_scripted.cpp gui/gui_scripted.h)
target_link_libraries(starcal PRIVATE starcal_gui starcal_flags)
target_compile_definitions(starcal PRIVATE STARCAL_VERSION="${PROJECT_VERSION}")

# The certificate names the software version and the git commit this build was configured from
# (a "-dirty" suffix when the tree had changes; "" outside a git checkout). Only exports.cpp uses them.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE _starcal_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_property(SOURCE gui/exports.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             STARCAL_VERSION="${PROJECT_VERSION}" STARCAL_GIT_COMMIT="${_starcal_commit}")
