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
              LIBS gs_imgcheck)
  target_include_directories(test_imgcheck_cli PRIVATE ${PROJECT_SOURCE_DIR}/app)
endif()
