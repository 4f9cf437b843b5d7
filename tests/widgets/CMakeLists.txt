# SPDX-License-Identifier: GPL-3.0-or-later
# Widget tests: one Qt Test executable per widget, and image-baseline tests of rendered
# scenes (cmake/VerstakImageTest.cmake). All run on the xcb platform; the suite runs ctest
# under xvfb-run.

# A Qt Test executable linked against the widgets library only (no application code).
function(verstak_widget_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE verstak_widgets Qt6::Test verstak_warnings)
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES LABELS widgets TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8;LANG=C.UTF-8")
endfunction()

verstak_widget_test(test_plotview test_plotview.cpp)
verstak_widget_test(test_report test_report.cpp)
verstak_widget_test(test_trendview test_trendview.cpp)
verstak_widget_test(test_pidscene test_pidscene.cpp)
# Historian (no display needed): the kill test SIGKILLs historian_writer mid-run.
add_executable(historian_writer historian_writer.cpp)
target_link_libraries(historian_writer PRIVATE verstak_widgets verstak_warnings)
verstak_widget_test(test_historian test_historian.cpp)
target_link_libraries(test_historian PRIVATE Qt6::Sql)
target_compile_definitions(test_historian PRIVATE HISTORIAN_WRITER="$<TARGET_FILE:historian_writer>")
add_dependencies(test_historian historian_writer)
verstak_widget_test(test_ganttview test_ganttview.cpp)
verstak_widget_test(test_heatmapview test_heatmapview.cpp)

# The image checker renders scenes registered by every scenes_*.cpp here (plots, VTK views).
if(NOT TARGET verstak_image_check)
  file(GLOB VERSTAK_IMAGE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes_*.cpp)
  add_executable(verstak_image_check image_check.cpp image_scenes.h image_scenes.cpp ${VERSTAK_IMAGE_SCENE_SOURCES})
  target_link_libraries(verstak_image_check PRIVATE verstak_widgets verstak_warnings)
  vtk_module_autoinit(TARGETS verstak_image_check MODULES ${VTK_LIBRARIES})
endif()

# One line per baseline image: tests/baselines/<NAME>.png.
verstak_image_test(NAME plot_two_series SCENE plot_two_series SIZE 640x400)
verstak_image_test(NAME plot_two_series_hidpi SCENE plot_two_series SIZE 640x400 DPR 2)
verstak_image_test(NAME plot_phase_portrait SCENE plot_phase_portrait SIZE 560x420)
verstak_image_test(NAME plot_log_y SCENE plot_log_y SIZE 640x400)
verstak_image_test(NAME plot_markers_hidden_series SCENE plot_markers_hidden_series SIZE 640x400)

# The VTK view's own tests, kept in their file by the VTK view's author; included last so
# that it may add verstak_image_test() lines for its scenes too.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vtk_tests.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/vtk_tests.cmake)
endif()

# Scalar points, grids, ellipsoids, glyphs and picking of SceneRenderer/VtkView.
add_executable(test_scene_fields test_scene_fields.cpp)
target_link_libraries(test_scene_fields PRIVATE verstak_widgets Qt6::Test verstak_warnings)
vtk_module_autoinit(TARGETS test_scene_fields MODULES ${VTK_LIBRARIES})
add_test(NAME widgets.test_scene_fields COMMAND test_scene_fields)
set_tests_properties(widgets.test_scene_fields PROPERTIES LABELS widgets TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8;LANG=C.UTF-8")
# Core text in Russian: loads the app's compiled translation from the build tree.
verstak_widget_test(test_core_text test_core_text.cpp)
target_compile_definitions(test_core_text PRIVATE VERSTAK_RU_QM="${CMAKE_BINARY_DIR}/app/verstak_ru.qm")
if(TARGET verstak_app_lib_lrelease)
  add_dependencies(test_core_text verstak_app_lib_lrelease)
endif()
