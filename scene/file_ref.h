/* file_ref: where a scene or vehicle file named another file (the RAO
 * table, the vehicle file, the foil polar). Errors about the named file then
 * say which file, line and key named it and what path it resolved to, not
 * just the path: "my.yaml:12: sea.rao_file: cannot open WAMIT file
 * 'nofile.3' (resolved to /abs/nofile.3): No such file or directory". */
#ifndef GS_FILE_REF_H
#define GS_FILE_REF_H

#include "../sim/error.h"
#include "ytree.h"

typedef struct gs_file_ref {
    char origin[512]; /* the file that names it, or "--set"; "" = not named (a default) */
    int line;         /* of the value; 0 for --set */
    char key[128];    /* full key path as the user writes it: "sea.rao_file" */
    char given[512];  /* the value as written */
    char path[512];   /* resolved relative to origin (what is opened) */
} gs_file_ref;

/* Fills ref from the value node n of key; path is the resolved path. */
void gs_file_ref_set(gs_file_ref *ref, const gs_ynode *n, const char *key, const char *path);

/* Checks that ref->path can be opened as a file; if not, an input error at
 * the naming line: "<key>: cannot open <what> '<given>' (resolved to
 * <absolute path>): <reason>". what: "WAMIT file", "polar file" ... */
int gs_file_ref_check_readable(const gs_file_ref *ref, const char *what, gs_error *err);

/* For an error found inside the named file (err names that file and line):
 * adds to the message where the file was named, "('<given>' named by <key>
 * at <origin>:<line>)", chaining "; ..." onto an earlier such note. Sets
 * err->file to the path if it is empty. No-op when ref is not named. */
void gs_file_ref_annotate(const gs_file_ref *ref, gs_error *err);

#endif
