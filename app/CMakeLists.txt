# The Qt shell (main window + one workspace per domain) and the command-line tool.
# One folder per workspace; cli/ is the separate command-line executable below.
set(VERSTAK_APP_FOLDERS shell sdre lamps dock cluster column plasma prs ins)
set(VERSTAK_APP_SOURCES)
foreach(folder ${VERSTAK_APP_FOLDERS})
  file(GLOB_RECURSE folder_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
  list(APPEND VERSTAK_APP_SOURCES ${folder_sources})
endforeach()
add_library(verstak_app_lib STATIC ${VERSTAK_APP_SOURCES})
target_include_directories(verstak_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(verstak_app_lib PUBLIC verstak_widgets Qt6::Multimedia PRIVATE verstak_warnings)

# Example studies and translations are compiled in as Qt resources, so the binaries
# work from any directory.
file(GLOB_RECURSE VERSTAK_STUDY_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/resources
     ${CMAKE_SOURCE_DIR}/resources/studies/*.json)
# Short recordings the example studies replay (Plasma) or read (the INS walking log: the raw
# IMU CSV, its time tags and the .pos; not the _sf.csv), extracted next to a copy of the study.
file(GLOB_RECURSE VERSTAK_RECORDING_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/resources
     ${CMAKE_SOURCE_DIR}/resources/recordings/*.h5 ${CMAKE_SOURCE_DIR}/resources/recordings/ins/*.pos
     ${CMAKE_SOURCE_DIR}/resources/recordings/ins/*.csv.tag ${CMAKE_SOURCE_DIR}/resources/recordings/ins/*/imu_1730.csv)
# The series and frames of the Plasma trials example, extracted the same way.
file(GLOB_RECURSE VERSTAK_TRIAL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/resources
     ${CMAKE_SOURCE_DIR}/resources/studies/plasma/trials/*.csv ${CMAKE_SOURCE_DIR}/resources/studies/plasma/trials/*.jpg)
set(VERSTAK_RESOURCE_FILES ${VERSTAK_STUDY_FILES} ${VERSTAK_RECORDING_FILES} ${VERSTAK_TRIAL_FILES})
foreach(f ${VERSTAK_RESOURCE_FILES})
  set_source_files_properties(${CMAKE_SOURCE_DIR}/resources/${f} PROPERTIES QT_RESOURCE_ALIAS ${f})
endforeach()
list(TRANSFORM VERSTAK_RESOURCE_FILES PREPEND ${CMAKE_SOURCE_DIR}/resources/)
qt_add_resources(verstak_app_lib "verstak_studies" PREFIX "/" FILES ${VERSTAK_RESOURCE_FILES})

file(GLOB VERSTAK_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/resources/translations/*.ts)
if(VERSTAK_TS_FILES)
  qt_add_translations(verstak_app_lib TS_FILES ${VERSTAK_TS_FILES} RESOURCE_PREFIX /i18n
                      LUPDATE_OPTIONS -no-obsolete)
endif()

add_executable(verstak main.cpp)
target_link_libraries(verstak PRIVATE verstak_app_lib verstak_warnings)
vtk_module_autoinit(TARGETS verstak MODULES ${VTK_LIBRARIES})

# The CLI needs the widgets (figures, report) and the study files, not the workspaces:
# the sanitizer build (scripts/sanitize) compiles only the core, the widgets and this.
add_executable(verstak-cli cli/main.cpp cli/cli.cpp cli/cli.h cli/interrupt.cpp cli/interrupt.h cli/mpi.cpp cli/mpi.h
               cli/output_dir.cpp cli/output_dir.h cli/parts.cpp cli/parts.h shell/StudyFile.cpp shell/StudyFile.h)
target_include_directories(verstak-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# MPI only here: under mpirun the CLI splits a command's work over the processes.
target_link_libraries(verstak-cli PRIVATE verstak_widgets verstak_warnings MPI::MPI_C)
# The C API from C++: keep OpenMPI's deprecated C++ bindings (libmpi_cxx) out.
target_compile_definitions(verstak-cli PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
vtk_module_autoinit(TARGETS verstak-cli MODULES ${VTK_LIBRARIES})
if(VERSTAK_SANITIZE)
  # Modules stay mapped until exit so that LeakSanitizer can name them (keep_modules.c).
  target_sources(verstak-cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/sanitize/keep_modules.c)
  target_link_options(verstak-cli PRIVATE -Wl,--export-dynamic-symbol=dlclose)
endif()
