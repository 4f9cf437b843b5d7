# Reusable Qt6 widgets shared by every tab: plots, 3D view, task runner, report writer.
file(GLOB VERSTAK_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(verstak_widgets STATIC ${VERSTAK_WIDGET_SOURCES})
target_include_directories(verstak_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(verstak_widgets
  PUBLIC verstak_core Qt6::Widgets Qt6::OpenGLWidgets Qt6::PrintSupport Qt6::Svg Qt6::Concurrent Qt6::Sql
         QCustomPlotQt6::QCustomPlotQt6 ${VTK_LIBRARIES}
  PRIVATE verstak_warnings)
vtk_module_autoinit(TARGETS verstak_widgets MODULES ${VTK_LIBRARIES})
