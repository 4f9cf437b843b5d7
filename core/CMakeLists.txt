# Qt-free numeric core: shared numerics + one folder per domain.
file(GLOB_RECURSE VERSTAK_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verstak_core STATIC ${VERSTAK_CORE_SOURCES})
target_include_directories(verstak_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(verstak_core PUBLIC VERSTAK_VERSION="${PROJECT_VERSION}")
target_link_libraries(verstak_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE verstak_warnings muparser::muparser verstak_sundials LAPACK::LAPACK)
