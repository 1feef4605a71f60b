# Renderer tests (render/): the sea mesh against the simulation's wave field
# (no GL, fast), frames rendered in-process at 320x180 (sizes, regions, the
# float where the camera says, determinism, OSMesa = EGL), and `glidesim
# render` as a subprocess (MP4 decoded back, PNGs across LP_NUM_THREADS, bad
# input -> exit 2), and the figure layout (view + live plot panels) at
# 320x180.
if(TARGET gs_render)
  pkg_check_modules(GS_RENDER_TEST_AV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
  gs_add_test(test_render_sea SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_sea.c LIBS gs_render)
  # the umbilical camera's framing, from the camera matrices (no GL)
  gs_add_test(test_render_camera SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_camera.c LIBS gs_render)
  gs_add_test(test_render_frame SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_frame.c LIBS gs_render)
  # Mesa and LLVM keep some allocations for the life of the process
  set_property(TEST test_render_frame APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/test_render_lsan.supp")
  gs_add_test(test_render_cable SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_cable.c LIBS gs_render)
  set_property(TEST test_render_cable APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/test_render_lsan.supp")
  gs_add_test(test_render_detail SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_detail.c LIBS gs_render)
  gs_add_test(test_render_post SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_post.c LIBS gs_render)
  set_property(TEST test_render_post APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/test_render_lsan.supp")
  gs_add_test(test_render_figure SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_figure.c LIBS gs_render)
  set_property(TEST test_render_figure APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/test_render_lsan.supp")
  gs_add_test(test_render_cli
              SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_cli.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
              LIBS gs_render PkgConfig::GS_RENDER_TEST_AV NO_SANITIZE)
  add_dependencies(test_render_cli glidesim)
  gs_add_test(test_render_video_keys
              SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_video_keys.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
              LIBS gs_render NO_SANITIZE)
  add_dependencies(test_render_video_keys glidesim)
  # the render's run folder: names, re-render, concurrent renders, signals
  gs_add_test(test_render_folder
              SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_render_folder.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
              LIBS PkgConfig::GS_RENDER_TEST_AV NO_SANITIZE)
  add_dependencies(test_render_folder glidesim)
  # edge values that once reached a float -> int cast out of range; render.* errors' lines
  gs_add_test(test_edge_values
              SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_edge_values.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
                      ${PROJECT_SOURCE_DIR}/app/progress.c
              LIBS gs_render)
  add_dependencies(test_edge_values glidesim)
endif()
