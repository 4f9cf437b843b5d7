verstak_qt_test(test_sdre_workspace test_sdre_workspace.cpp)
verstak_qt_test(test_lamps_workspace test_lamps_workspace.cpp)
verstak_qt_test(test_cluster_workspace test_cluster_workspace.cpp)
verstak_qt_test(test_dock_workspace test_dock_workspace.cpp)
verstak_qt_test(test_column_workspace test_column_workspace.cpp)
verstak_qt_test(test_workspace_shell test_workspace_shell.cpp)
verstak_qt_test(test_plasma_workspace test_plasma_workspace.cpp)
verstak_qt_test(test_ins_workspace test_ins_workspace.cpp)
verstak_qt_test(test_prs_workspace test_prs_workspace.cpp)
find_program(VERSTAK_PYTHON NAMES python3 REQUIRED)
# Start-up of the real binary: first window exposed with every tab's example loaded, not run.
add_test(NAME gui.startup COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_startup.py $<TARGET_FILE:verstak>
                                  ${CMAKE_CURRENT_BINARY_DIR}/work-startup)
set_tests_properties(gui.startup PROPERTIES LABELS gui TIMEOUT 900)
