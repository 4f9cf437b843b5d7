# Test suite. Core tests: GoogleTest, no Qt. Widget/GUI tests: Qt Test on the xcb
# platform (scripts/test runs ctest under xvfb-run). CLI tests run the real binary.
find_package(GTest REQUIRED)
include(VerstakImageTest)

# Every tests/core/test_*.cpp is one GoogleTest executable.
file(GLOB VERSTAK_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(source ${VERSTAK_CORE_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(core_${name} ${source})
  target_link_libraries(core_${name} PRIVATE verstak_core GTest::gtest_main verstak_warnings)
  set_target_properties(core_${name} PROPERTIES AUTOMOC OFF)
  target_compile_definitions(core_${name} PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME core.${name} COMMAND core_${name})
  set_tests_properties(core.${name} PROPERTIES LABELS core TIMEOUT 300)
endforeach()

# Qt Test executables for widgets and whole workspaces; they need a display (xcb).
function(verstak_qt_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE verstak_app_lib Qt6::Test verstak_warnings)
  target_compile_definitions(${name} PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  add_test(NAME gui.${name} COMMAND ${name})
  # Qt Test's 300 s per-function watchdog is a hang guard, not a speed test: on a loaded
  # machine the Column tab's two simulated hours take longer, so it is raised here.
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 1200
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8;LANG=C.UTF-8;QTEST_FUNCTION_TIMEOUT=900000")
endfunction()

add_subdirectory(widgets)
add_subdirectory(gui)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(fuzz)
