# starcal_widgets: reusable Qt widgets (plots, editors, views). They know nothing about files
# or devices; they take core types (Plan, Scenario, HistoryRow, ...) and show or edit them.
add_library(starcal_widgets STATIC
  plotstyle.cpp plotstyle.h
  presentation.cpp presentation.h
  uithrottle.cpp uithrottle.h
  timeplot.cpp timeplot.h
  observabilityplot.cpp observabilityplot.h
  innovationplot.cpp innovationplot.h
  starfieldview.cpp starfieldview.h
  planmodel.cpp planmodel.h
  planeditor.cpp planeditor.h
  plantimeline.cpp plantimeline.h
  scenarioform.cpp scenarioform.h
  skyview.cpp skyview.h
  allanplot.cpp allanplot.h
)
set_target_properties(starcal_widgets PROPERTIES AUTOMOC ON)
target_include_directories(starcal_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(starcal_widgets
  PUBLIC starcal_core Qt6::Widgets Qt6::PrintSupport Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE starcal_flags)
