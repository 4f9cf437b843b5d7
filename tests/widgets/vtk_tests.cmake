# VtkView (Qt6 <-> VTK bridge) and SceneRenderer tests; include()d from
# tests/widgets/CMakeLists.txt. QOpenGLWidget cannot render on Qt's offscreen platform,
# so the test runs on xcb and needs an X display (scripts/test uses xvfb-run, where
# Mesa's llvmpipe provides OpenGL 3.2+). The second entry repeats it at device pixel
# ratio 2 to cover the HiDPI paths.
add_executable(test_vtkview ${CMAKE_CURRENT_LIST_DIR}/test_vtkview.cpp)
target_link_libraries(test_vtkview PRIVATE verstak_widgets Qt6::Test verstak_warnings)
vtk_module_autoinit(TARGETS test_vtkview MODULES ${VTK_LIBRARIES})

add_test(NAME widgets.test_vtkview COMMAND test_vtkview)
add_test(NAME widgets.test_vtkview_hidpi COMMAND test_vtkview)
set_tests_properties(widgets.test_vtkview PROPERTIES LABELS widgets TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8;LANG=C.UTF-8")
set_tests_properties(widgets.test_vtkview_hidpi PROPERTIES LABELS widgets TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# VTK scenes against their baselines (Mesa llvmpipe under Xvfb renders them
# deterministically; 0.003 absorbs sub-pixel differences, a 0.3° camera turn fails).
verstak_image_test(NAME vtk_phase3d SCENE vtk_phase3d SIZE 640x480 THRESHOLD 0.003)
verstak_image_test(NAME vtk_phase3d_hidpi SCENE vtk_phase3d SIZE 640x480 DPR 2 THRESHOLD 0.003)
verstak_image_test(NAME vtk_helix SCENE vtk_helix SIZE 480x480 THRESHOLD 0.003)
