# The CLI tested as a user runs it: the real binary on the shipped example studies.
find_program(VERSTAK_PYTHON NAMES python3 REQUIRED)
foreach(case sdre_article sdre_override sdre_bad_input usage lamps_analyze lamps_article dock_network cluster_article
             column_article)
  add_test(NAME cli.${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
