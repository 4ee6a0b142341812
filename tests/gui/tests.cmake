# GUI tests (Qt Test, QTEST_MAIN, offscreen). Included from tests/CMakeLists.txt.
if(NOT STARCAL_BUILD_GUI OR NOT TARGET Qt6::Widgets)
  return()
endif()
foreach(_t tst_planeditor tst_guirun tst_guiexport tst_i18n tst_skyview tst_guicertificate tst_guiwhatif)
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
