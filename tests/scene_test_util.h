/* scene_test_util: helpers for the scene tests: write a scene text to a
 * file in the build tree and load it. */
#ifndef GS_SCENE_TEST_UTIL_H
#define GS_SCENE_TEST_UTIL_H

#include "../scene/scene.h"

/* Writes text to <build>/scene_tests/<name>.yaml; returns the path (static buffer). */
const char *scene_test_write(const char *name, const char *text);
/* Writes text to <build>/scene_tests/<file_name> (any extension); returns the path (static buffer). */
const char *scene_test_write_file(const char *file_name, const char *text);
/* The folder the files go to, through realpath() (static buffer). */
const char *scene_test_dir_real(void);
/* Loads text as a scene with optional --set values; returns gs_scene_load's result. */
int scene_test_load(gs_scene *sc, const char *name, const char *text, const char *const *sets, int nsets,
                    gs_error *err);

#endif
