# SPDX-License-Identifier: GPL-3.0-or-later
#
# Image-baseline tests, one CMake line each (after f3d's f3d_test):
#
#   verstak_image_test(NAME plot_log_y SCENE plot_log_y [THRESHOLD 0.001] [SIZE 640x400] [DPR 2])
#
# adds the CTest test "image.<NAME>", which runs verstak_image_check to render the named
# scene (registered with ImageSceneRegistrar in tests/widgets/scenes_*.cpp) and compare it
# with tests/baselines/<NAME>.png. The rendering is always written to
# <build>/Testing/Temporary/<NAME>.png; on failure a <NAME>.diff.png marks what differs.
#
# Metric (see tests/widgets/image_check.cpp): both images get a 3×3 box blur, which absorbs
# one-pixel antialiasing and glyph jitter; the difference is the fraction of pixels whose
# blurred colour differs by more than 24/255 in any channel. THRESHOLD is the largest
# fraction accepted (default 0.001, i.e. 0.1 % of the pixels).
#
# A new or intentionally changed picture: run the test, look at the written image, and if it
# is right copy it to tests/baselines/<NAME>.png and commit it.
#
# The checker executable (target verstak_image_check) is created once, in
# tests/widgets/CMakeLists.txt, before any verstak_image_test() call.

# The repository root, from this file's location, so a scratch project that includes the
# module still finds the committed baselines.
get_filename_component(VERSTAK_IMAGE_TEST_REPO_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

function(verstak_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;SCENE;THRESHOLD;SIZE;DPR" "LABELS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "verstak_image_test: unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_NAME OR NOT arg_SCENE)
    message(FATAL_ERROR "verstak_image_test: NAME and SCENE are required")
  endif()
  if(NOT TARGET verstak_image_check)
    message(FATAL_ERROR "verstak_image_test(${arg_NAME}): the verstak_image_check target does not exist yet; "
                        "it is created in tests/widgets/CMakeLists.txt")
  endif()
  if(NOT DEFINED arg_THRESHOLD)
    set(arg_THRESHOLD 0.001)
  endif()
  if(NOT DEFINED arg_SIZE)
    set(arg_SIZE 640x400)
  endif()
  if(NOT arg_SIZE MATCHES "^[0-9]+x[0-9]+$")
    message(FATAL_ERROR "verstak_image_test(${arg_NAME}): SIZE must look like 640x400, got '${arg_SIZE}'")
  endif()
  if(NOT DEFINED arg_DPR)
    set(arg_DPR 1)
  endif()

  add_test(NAME image.${arg_NAME}
           COMMAND verstak_image_check
                   --scene ${arg_SCENE}
                   --size ${arg_SIZE}
                   --dpr ${arg_DPR}
                   --baseline ${VERSTAK_IMAGE_TEST_REPO_ROOT}/tests/baselines/${arg_NAME}.png
                   --threshold ${arg_THRESHOLD}
                   --output ${CMAKE_BINARY_DIR}/Testing/Temporary/${arg_NAME}.png)
  set(labels widgets image ${arg_LABELS})
  # xcb (under xvfb-run in the suite) because VTK scenes render through QOpenGLWidget.
  set_tests_properties(image.${arg_NAME} PROPERTIES
                       LABELS "${labels}"
                       TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;LC_ALL=C.UTF-8;LANG=C.UTF-8")
endfunction()
