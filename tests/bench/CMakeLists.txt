# Benchmarks: plain executables (not tests); scripts/bench runs them.
add_executable(bench_care bench_care.cpp)
target_link_libraries(bench_care PRIVATE verstak_core verstak_warnings)

# Lamps: full 1 nm spectrum analysis (CCT, CIE 13.3 Ra/R1-R14, TM-30) vs a NumPy peer,
# run as: bench_lamps --python-peer tests/bench/lamps_numpy.py
add_executable(bench_lamps bench_lamps.cpp)
target_link_libraries(bench_lamps PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_lamps PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# SDRE closed-loop simulation speed: full SDRE vs the article's suboptimal method vs LQR.
add_executable(bench_sdre bench_sdre.cpp)
target_link_libraries(bench_sdre PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_sdre PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Dock: Monte Carlo trials/s of the measurement chain (all cores) and the 200×200 placement
# heat map vs a NumPy peer, run as: bench_dock [--python-peer tests/bench/dock_numpy.py]
add_executable(bench_dock bench_dock.cpp)
target_link_libraries(bench_dock PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_dock PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Dock: the least-squares adjustment of a 200-point, 6-station network (observations/s) next
# to the minimum-distance and plane + trigonometric-height solutions.
add_executable(bench_dock_adjustment bench_dock_adjustment.cpp)
target_link_libraries(bench_dock_adjustment PRIVATE verstak_core verstak_warnings)

# Cluster: simulated lots per second and the 6435-order exhaustive search of the article's lot.
add_executable(bench_cluster bench_cluster.cpp)
target_link_libraries(bench_cluster PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_cluster PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Historian: archive inserts per second (batched transactions vs autocommit, batch sizes).
add_executable(bench_historian bench_historian.cpp)
target_link_libraries(bench_historian PRIVATE verstak_widgets Qt6::Sql verstak_warnings)

# Column: simulated seconds per wall second of the two-column plant (both schemes) and RSS
# after 1 and 24 simulated hours.
add_executable(bench_column bench_column.cpp)
target_link_libraries(bench_column PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_column PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Plasma: sustained simulated rate with analysis keeping up, latency, CPU share at 1 MS/s,
# analysis per record vs bare FFTW.
add_executable(bench_plasma bench_plasma.cpp)
target_link_libraries(bench_plasma PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_plasma PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# PRS: contact-point solves/s against SciPy's least_squares (LM), equilibrium solves/s with
# rigid and elastic bodies, Monte Carlo samples/s on 1 and 2 threads.
add_executable(bench_prs bench_prs.cpp)
target_link_libraries(bench_prs PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_prs PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# INS: steps/s of every estimator on the article's simulation vs a NumPy KF peer,
# run as: bench_ins [--python-peer tests/bench/ins_numpy.py]
add_executable(bench_ins bench_ins.cpp)
target_link_libraries(bench_ins PRIVATE verstak_core verstak_warnings)
target_compile_definitions(bench_ins PRIVATE VERSTAK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
