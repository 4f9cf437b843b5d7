# Qt-free numeric core: shared numerics + one folder per domain.
file(GLOB_RECURSE VERSTAK_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verstak_core STATIC ${VERSTAK_CORE_SOURCES})
target_include_directories(verstak_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(verstak_core PROPERTIES AUTOMOC OFF) # Qt-free: nothing for moc
target_compile_definitions(verstak_core PUBLIC VERSTAK_VERSION="${PROJECT_VERSION}")
target_link_libraries(verstak_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json HDF5::HDF5 verstak_fftw
  PRIVATE verstak_warnings Boost::headers muparser::muparser verstak_sundials LAPACK::LAPACK verstak_fuzzylite PNG::PNG JPEG::JPEG)

# ---- Lamps: CIE tables compiled into the core ----------------------------------
# Each resources/colorimetry/*.csv becomes a generated .cpp in the build tree with a
# function verstak::lamps::embedded::<stem>() returning the file's text (see
# core/lamps/tables.cpp), so the core needs no resource files at run time.
set(VERSTAK_LAMPS_TABLES cie1931_2deg_cmf cie1964_10deg_cmf cie_d_series_components cie_illuminant_A
    cie_fl_F1_F12 cie_tcs_13_3 tm30_ces99 tm30_ces99_1nm)
set(VERSTAK_LAMPS_TABLE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../resources/colorimetry)
set(VERSTAK_LAMPS_EMBED_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/lamps/embed_csv.cmake)
foreach(table ${VERSTAK_LAMPS_TABLES})
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/lamps_tables/${table}.cpp)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${VERSTAK_LAMPS_TABLE_DIR}/${table}.csv -DOUTPUT=${generated}
            -DSYMBOL=${table} -P ${VERSTAK_LAMPS_EMBED_SCRIPT}
    DEPENDS ${VERSTAK_LAMPS_TABLE_DIR}/${table}.csv ${VERSTAK_LAMPS_EMBED_SCRIPT}
    COMMENT "Embedding colorimetry table ${table}.csv"
    VERBATIM)
  target_sources(verstak_core PRIVATE ${generated})
endforeach()

# The Monte Carlo kernel: without errno, std::sqrt is one instruction and
# its loops over trials vectorise (results are unchanged; errno is never read there).
set_source_files_properties(dock/chain.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
