# Fuzz targets: one per parser of user input, tests/fuzz/fuzz_<target>.cpp defining
# LLVMFuzzerTestOneInput, with its seed corpus (and every crash reproducer) in
# corpus/<target>/. Register a target with one line: verstak_fuzz_target(<target>)
# (extra arguments: more sources or libraries to link, e.g. verstak_app_lib).
#
# Normal build: each target is linked with replay.cpp and CTest replays the corpus
# (test fuzz.<target>), so a fixed crash stays fixed. With -DVERSTAK_FUZZ=ON and clang
# (scripts/fuzz), the targets are libFuzzer binaries with -fsanitize=fuzzer,address,undefined.
set(VERSTAK_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
if(NOT VERSTAK_FUZZ)
  add_library(verstak_fuzz_replay STATIC replay.cpp)
  set_target_properties(verstak_fuzz_replay PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  target_link_libraries(verstak_fuzz_replay PRIVATE verstak_warnings)
endif()

function(verstak_fuzz_target name)
  set(sources fuzz_${name}.cpp)
  set(libraries verstak_core)
  foreach(extra ${ARGN})
    if(TARGET ${extra})
      list(APPEND libraries ${extra})
    else()
      list(APPEND sources ${extra})
    endif()
  endforeach()
  add_executable(fuzz_${name} ${sources})
  set_target_properties(fuzz_${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
  target_link_libraries(fuzz_${name} PRIVATE ${libraries} verstak_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  if(VERSTAK_FUZZ)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    target_link_libraries(fuzz_${name} PRIVATE verstak_fuzz_replay)
    add_test(NAME fuzz.${name} COMMAND fuzz_${name} ${VERSTAK_FUZZ_CORPUS}/${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

verstak_fuzz_target(json)
verstak_fuzz_target(set_override)
verstak_fuzz_target(study_sdre)
verstak_fuzz_target(study_lamps)
verstak_fuzz_target(study_dock)
verstak_fuzz_target(study_cluster)
verstak_fuzz_target(study_column)
verstak_fuzz_target(lamps_spectrum)
verstak_fuzz_target(dock_angles)
