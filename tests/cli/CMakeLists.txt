# The CLI tested as a user runs it: the real binary on the shipped example studies.
find_program(VERSTAK_PYTHON NAMES python3 REQUIRED)
foreach(case sdre_article sdre_override sdre_bad_input usage lamps_analyze lamps_article dock_network cluster_article
             column_article)
  add_test(NAME cli.${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
# The cluster domain's own cases (simulate, layout search under mpirun and with a
# checkpoint); exit 77 = skipped without mpirun.
foreach(case cluster_simulate cluster_mpi cluster_checkpoint)
  add_test(NAME cli.${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cluster.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()
# Column: Skogestad and Morari's column A, open loop (identification) and closed loop.
foreach(case open_loop closed_loop)
  add_test(NAME cli.column_${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_column.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-column_${case})
  set_tests_properties(cli.column_${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
# Bad input (issue 13): exit codes, one-line errors naming file and field, bounded memory.
foreach(case utf8 numbers files messages help limits threads signals warnings)
  add_test(NAME cli.hardening_${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_hardening.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-hardening-${case})
  set_tests_properties(cli.hardening_${case} PROPERTIES LABELS "cli;hardening" TIMEOUT 600)
endforeach()
# Dock: plausibility warnings, the adjustment's residuals, points not measured.
foreach(case dock_plausibility dock_adjustment dock_not_measured)
  add_test(NAME cli.${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_dock.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
# Plasma: the simulated run with its recording, the offline analysis, bad recordings.
foreach(case run short bad channels supervise)
  add_test(NAME cli.plasma_${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plasma.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-plasma_${case})
  set_tests_properties(cli.plasma_${case} PROPERTIES LABELS cli TIMEOUT 900)
endforeach()
# PRS: `prs run` on the published standard PRS, bad input, mpirun -n 2 and -n 3 = one process.
foreach(case published bad_input mpi)
  add_test(NAME cli.prs_${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_prs.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-prs_${case})
  set_tests_properties(cli.prs_${case} PROPERTIES LABELS cli TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()
# INS: the article's set-up, bad input, the Monte Carlo split under mpirun (77 = no mpirun),
# the real walking log and its cases split under mpirun.
foreach(case ins_article ins_bad_input ins_mpi ins_walk ins_walk_mpi)
  add_test(NAME cli.${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ins.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
# Lamps: photon quantities (PPF, bands, µmol/J, PPFD per klx) against closed forms.
foreach(case line blackbody options article)
  add_test(NAME cli.lamps_photon_${case}
           COMMAND ${VERSTAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lamps.py ${case} $<TARGET_FILE:verstak-cli>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-lamps_photon_${case})
  set_tests_properties(cli.lamps_photon_${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()
