# imgcheck tests: PNG decoding, exact and perceptual hashes, the YIQ pixel
# comparison and the `glidesim hash` / `glidesim compare` commands. All test
# pictures are drawn procedurally (tests/test_imgcheck_synth.h).
if(TARGET gs_imgcheck)
  gs_add_test(test_imgcheck_hash SOURCES test_imgcheck_hash.c
              LIBS gs_imgcheck PkgConfig::XXHASH PkgConfig::PNG)
  gs_add_test(test_imgcheck_compare SOURCES test_imgcheck_compare.c LIBS gs_imgcheck)
  # The commands are linked in directly, so this test does not need the
  # whole glidesim executable (and its renderer) to build.
  gs_add_test(test_imgcheck_cli
              SOURCES test_imgcheck_cli.c ${PROJECT_SOURCE_DIR}/app/cmd_hash.c
                      ${PROJECT_SOURCE_DIR}/app/cmd_compare.c
              LIBS gs_imgcheck gs_scene)
  target_include_directories(test_imgcheck_cli PRIVATE ${PROJECT_SOURCE_DIR}/app)
endif()

# Golden frames (tests/golden): the regression check itself, as a user runs
# it, and the proof that it fails when it should (mutations, seeds) and that
# frames are deterministic across backends and llvmpipe thread counts. Both
# need the renderer; they run the built glidesim and stay out of the
# sanitizer build (a sanitized simulation would only slow them down).
if(TARGET gs_imgcheck AND TARGET gs_render)
  add_test(NAME golden_regression
           COMMAND glidesim golden --out ${PROJECT_BINARY_DIR}/Testing/Temporary/golden-out)
  set_tests_properties(golden_regression PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       LABELS golden)
  gs_add_test(test_imgcheck_golden SOURCES test_imgcheck_golden.c LIBS gs_imgcheck
              LABELS golden NO_SANITIZE)
endif()

# baseline.json through jansson, numbers range-checked (no rendering).
if(TARGET gs_imgcheck AND TARGET gs_render)
  gs_add_test(test_golden_baseline
              SOURCES test_golden_baseline.c scene_test_util.c ${PROJECT_SOURCE_DIR}/app/golden_baseline.c
                      ${PROJECT_SOURCE_DIR}/app/golden_case.c ${PROJECT_SOURCE_DIR}/app/golden_identity.c
                      ${PROJECT_SOURCE_DIR}/app/atomic_file.c
              LIBS gs_scene gs_imgcheck gs_render gs_sim)
  target_include_directories(test_golden_baseline PRIVATE ${PROJECT_SOURCE_DIR}/app)
endif()
