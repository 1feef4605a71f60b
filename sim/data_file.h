/* data_file: opening a data file a scene names (WAMIT .3, foil polar) so
 * that reading it always ends. Only a regular file is accepted — a FIFO,
 * a character device such as /dev/zero, a folder is refused before a byte
 * is read (a FIFO opened without O_NONBLOCK would block, /dev/zero never
 * ends) — its size is bounded, and a NUL byte, which text parsers would
 * silently take for the end of a line, is an error naming its line. */
#ifndef GS_DATA_FILE_H
#define GS_DATA_FILE_H

#include <stdio.h>

#include "error.h"

/* The largest data file read: a WAMIT file for 200 periods x 72 headings x
 * 6 modes is about 7 MB. */
#define GS_DATA_FILE_MAX_BYTES (64L * 1024 * 1024)

/* Why path is not a regular file ("a FIFO", "a character device", ...),
 * or NULL when it is one (or does not exist: fopen reports that). */
const char *gs_data_file_not_regular(const char *path);

/* Opens path for reading after the checks above; NULL with err (kind
 * GS_ERR_INPUT, file path, the NUL byte's line, key) on failure. */
FILE *gs_data_file_open(const char *path, const char *key, gs_error *err);

#endif
