# GUI tests (Qt Test, QTEST_MAIN, offscreen). Included from tests/CMakeLists.txt.
if(NOT STARCAL_BUILD_GUI OR NOT TARGET Qt6::Widgets)
  return()
endif()
foreach(_t tst_planeditor tst_guirun tst_guiexport tst_i18n tst_skyview tst_guicertificate tst_guiwhatif tst_guireplayplan)
  add_executable(${_t} ${CMAKE_CURRENT_SOURCE_DIR}/gui/${_t}.cpp)
  target_link_libraries(${_t} PRIVATE starcal_gui starcal_widgets starcal_core starcal_flags Qt6::Test)
  set_target_properties(${_t} PROPERTIES AUTOMOC ON)
  add_test(NAME ${_t} COMMAND ${_t})
  set_tests_properties(${_t} PROPERTIES LABELS widget TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
# Live calibration in the workbench: replay, UDP loopback, link settings (issue #5).
add_executable(tst_guilive ${CMAKE_CURRENT_SOURCE_DIR}/gui/tst_guilive.cpp)
target_link_libraries(tst_guilive PRIVATE starcal_gui starcal_widgets starcal_core starcal_flags Qt6::Test Qt6::Network)
set_target_properties(tst_guilive PROPERTIES AUTOMOC ON)
add_test(NAME tst_guilive COMMAND tst_guilive)
set_tests_properties(tst_guilive PROPERTIES LABELS "widget;live" TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The "Design plan..." dialog (issue 14).
add_executable(tst_designdialog ${CMAKE_CURRENT_SOURCE_DIR}/gui/tst_designdialog.cpp)
target_link_libraries(tst_designdialog PRIVATE starcal_gui starcal_widgets starcal_core starcal_flags Qt6::Test)
set_target_properties(tst_designdialog PROPERTIES AUTOMOC ON)
add_test(NAME tst_designdialog COMMAND tst_designdialog)
set_tests_properties(tst_designdialog PROPERTIES LABELS widget TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The next best maneuver in the procedure panel (issue 14): simulation and replay of a hold-only session.
add_executable(tst_guinextbest ${CMAKE_CURRENT_SOURCE_DIR}/gui/tst_guinextbest.cpp)
target_link_libraries(tst_guinextbest PRIVATE starcal_gui starcal_widgets starcal_core starcal_flags Qt6::Test)
set_target_properties(tst_guinextbest PROPERTIES AUTOMOC ON)
add_test(NAME tst_guinextbest COMMAND tst_guinextbest)
set_tests_properties(tst_guinextbest PROPERTIES LABELS widget TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The main job prints nothing alarming (issue 13 item 6): runs scripts/setup.sh's "run" commands.
add_executable(tst_mainjob ${CMAKE_CURRENT_SOURCE_DIR}/gui/tst_mainjob.cpp)
target_link_libraries(tst_mainjob PRIVATE starcal_widgets starcal_core starcal_flags Qt6::Test Qt6::Widgets)
target_compile_definitions(tst_mainjob PRIVATE STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(tst_mainjob PROPERTIES AUTOMOC ON)
add_dependencies(tst_mainjob starcal starcal-cli)
add_test(NAME tst_mainjob COMMAND tst_mainjob)
set_tests_properties(tst_mainjob PROPERTIES LABELS "widget;e2e" TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The one UI throttle (widgets/uithrottle.h).
add_executable(tst_uithrottle ${CMAKE_CURRENT_SOURCE_DIR}/gui/tst_uithrottle.cpp)
target_link_libraries(tst_uithrottle PRIVATE starcal_widgets starcal_flags Qt6::Test)
set_target_properties(tst_uithrottle PROPERTIES AUTOMOC ON)
add_test(NAME tst_uithrottle COMMAND tst_uithrottle)
set_tests_properties(tst_uithrottle PROPERTIES LABELS "widget" TIMEOUT 60 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# The certificate of a live session (issue 22): a simulated device on a TCP loopback.
target_link_libraries(tst_guicertificate PRIVATE Qt6::Network)
# The scripted replay's certificate (issue 22, item 4) runs the starcal binary.
target_compile_definitions(tst_guireplayplan PRIVATE STARCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(tst_guireplayplan starcal)
