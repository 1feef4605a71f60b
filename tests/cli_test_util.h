/* cli_test_util: running $GLIDESIM as a subprocess in tests, capturing its
 * output, and small file helpers. */
#ifndef GS_CLI_TEST_UTIL_H
#define GS_CLI_TEST_UTIL_H

#include <stddef.h>

typedef struct cli_result {
    int status;          /* exit status, or -1 if it did not exit normally */
    char *out, *err;     /* captured stdout / stderr (malloc'd, NUL-terminated) */
} cli_result;

/* Runs $GLIDESIM with args (NULL-terminated), in the folder cwd (NULL: the
 * test's own). */
cli_result cli_run(const char *cwd, const char *const *args);
void cli_result_free(cli_result *r);

/* A fresh empty folder <build>/cli_tests/<name> (removed first if present). */
const char *cli_fresh_dir(const char *name, char *buf, size_t size);
/* Whole file, or NULL; *len gets its length. */
char *cli_read_file(const char *path, size_t *len);
int cli_path_exists(const char *path);
/* Entries in a folder (excluding . and ..), -1 if it cannot be read. */
int cli_dir_count(const char *path);

#endif
