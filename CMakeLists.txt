# Verstak — engineering workbench. GPL-3.0-or-later.
cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's CMake package asks for MPI's C component.
project(Verstak VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Engineering workbench: SDRE, Column, Cluster, Lamps, Dock, ...")

# Rebuilds of the same sources (several build trees, CI re-runs) come from ccache when
# it is installed; nothing changes without it.
find_program(VERSTAK_CCACHE ccache)
if(VERSTAK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${VERSTAK_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VERSTAK_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

option(VERSTAK_BUILD_TESTS "Build the test suite" ON)
option(VERSTAK_WERROR "Treat warnings in our code as errors" OFF)
# scripts/sanitize: AddressSanitizer + UndefinedBehaviorSanitizer on everything we compile.
option(VERSTAK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# scripts/fuzz: clang, libFuzzer binaries for tests/fuzz (instrumented core).
option(VERSTAK_FUZZ "Build the fuzz targets as libFuzzer binaries (clang)" OFF)
if(VERSTAK_SANITIZE OR VERSTAK_FUZZ)
  # -fno-sanitize-recover: a UBSan finding fails the test instead of printing a line.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VERSTAK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VERSTAK_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for our targets only (third-party headers are included as SYSTEM).
add_library(verstak_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports a false -Wrestrict inside <bits/char_traits.h> for plain
# std::string concatenation at -O2 (GCC bug 105329), which is not about our code.
# -Wshadow=local is GCC's spelling; clang (scripts/fuzz) would warn that it does not know it.
target_compile_options(verstak_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                       $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
                       $<$<BOOL:${VERSTAK_WERROR}>:-Werror>)

# ---- third-party -------------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# Boost.Math (header-only): χ² quantiles for the INS filters' consistency tests.
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)
find_package(LAPACK REQUIRED)
find_package(Boost 1.74 REQUIRED) # header-only: Boost.Math quantiles (Dock adjustment tests)
find_library(SUNDIALS_CVODE sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL sundials_nvecserial REQUIRED)
find_library(SUNDIALS_SUNMATRIXDENSE sundials_sunmatrixdense REQUIRED)
find_library(SUNDIALS_SUNLINSOLDENSE sundials_sunlinsoldense REQUIRED)
find_library(SUNDIALS_SUNMATRIXBAND sundials_sunmatrixband REQUIRED)
find_library(SUNDIALS_SUNLINSOLBAND sundials_sunlinsolband REQUIRED)
add_library(verstak_sundials INTERFACE)
target_link_libraries(verstak_sundials INTERFACE ${SUNDIALS_CVODE} ${SUNDIALS_NVECSERIAL}
                      ${SUNDIALS_SUNMATRIXDENSE} ${SUNDIALS_SUNLINSOLDENSE}
                      ${SUNDIALS_SUNMATRIXBAND} ${SUNDIALS_SUNLINSOLBAND})

# fuzzylite (GPL-3) ships no CMake package on Debian: library + headers under fl/.
find_library(FUZZYLITE_LIBRARY fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h REQUIRED)
add_library(verstak_fuzzylite INTERFACE)
target_link_libraries(verstak_fuzzylite INTERFACE ${FUZZYLITE_LIBRARY})
target_include_directories(verstak_fuzzylite SYSTEM INTERFACE ${FUZZYLITE_INCLUDE_DIR})

# Plasma: FFTW for the spectra, HDF5 (serial build, 1.10 with SWMR) for the recordings.
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
add_library(verstak_fftw INTERFACE)
target_link_libraries(verstak_fftw INTERFACE ${FFTW3_LIBRARY})
target_include_directories(verstak_fftw SYSTEM INTERFACE ${FFTW3_INCLUDE_DIR})
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
# Plasma: frames of the plasma cloud (libpng, libjpeg-turbo), decoded in the Qt-free core.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport Concurrent Svg
             Sql Multimedia LinguistTools Test)
find_package(QCustomPlotQt6 REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
# Only rendering modules: Debian's VTK::GUISupportQt is built for Qt5 and must not be linked.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources FiltersCore
             FiltersGeneral RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
             InteractionStyle InteractionWidgets IOImage)

qt_standard_project_setup()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(VERSTAK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
