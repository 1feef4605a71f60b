# The paper comparison as a test: the claims of Li, Gu & Zhu (2025) that the
# model must reproduce. Slow under the sanitizers (27 runs of 200 s), so it
# runs in the release build only.
gs_add_test(test_validation SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_validation.c
            ${PROJECT_SOURCE_DIR}/app/validation.c LIBS gs_scene gs_sim NO_SANITIZE)
