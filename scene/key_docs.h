/* key_docs: the "Range" column of docs/scenes.md, generated from the same
 * key tables the loader checks (the scene's and the vehicle file's), so the
 * documented ranges cannot drift from the enforced ones. `glidesim keys`
 * lists the tables, checks the docs against them and rewrites the column;
 * tests/test_key_docs.c fails when docs/scenes.md does not match. */
#ifndef GS_KEY_DOCS_H
#define GS_KEY_DOCS_H

#include <stddef.h>
#include <stdio.h>

#include "keys.h"

/* A number as the docs and messages write it: 0.1, 360, 12000, 1e6, 1e-5
 * (no "e+06"); unicode != 0 writes a negative with U+2212 (the docs' minus). */
void gs_key_number_text(double v, int unicode, char *buf, size_t size);

/* The documented range of one key: "(0, 0.1]", "[2, 16384], even",
 * "`newman`, `mean`, `off`", "[0, 2^64)", or "" when the key has none. */
void gs_key_range_text(const gs_key_spec *s, char *buf, size_t size);

/* Writes every scene key ("vehicle.*" via the vehicle file's table) as
 * "name<TAB>type<TAB>range" lines. */
void gs_key_docs_list(FILE *out);

/* Checks the key tables of a Markdown file (docs/scenes.md) against the key
 * tables: every documented key exists, its Range cell starts with the
 * generated range, and every key is documented. With update != 0 the Range
 * cells are rewritten in place (what follows the range in a cell is kept).
 * Each problem is one line on report. Returns the number of problems left
 * (after an update: the ones an update cannot fix, such as an undocumented
 * key), or -1 if the file cannot be read or written. */
int gs_key_docs_check(const char *md_path, int update, FILE *report);

#endif
