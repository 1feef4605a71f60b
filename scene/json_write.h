/* json_write: a tiny streaming JSON writer (pretty-printed, two-space
 * indent) for summary.json and the resolved scene. Non-finite numbers are
 * written as null, since JSON has no NaN. */
#ifndef GS_JSON_WRITE_H
#define GS_JSON_WRITE_H

#include <stdint.h>
#include <stdio.h>

#define GS_JSON_MAX_DEPTH 32

typedef struct gs_json {
    FILE *f;
    int indent; /* spaces before depth 0 lines */
    int depth;
    int count[GS_JSON_MAX_DEPTH]; /* values written in each open container */
    int inline_from;              /* containers at this depth and deeper stay on one line */
    int after_key;
} gs_json;

/* indent: the column the caller's current line is indented by, so an object
 * can be embedded as the value of an enclosing key. */
void gs_json_init(gs_json *j, FILE *f, int indent);
void gs_json_object_begin(gs_json *j);
void gs_json_object_end(gs_json *j);
void gs_json_array_begin(gs_json *j);
/* An array written on one line: [[0, 20], [100, -50]]. */
void gs_json_array_begin_inline(gs_json *j);
void gs_json_array_end(gs_json *j);
void gs_json_key(gs_json *j, const char *key);
void gs_json_number(gs_json *j, double v);
void gs_json_int(gs_json *j, long long v);
void gs_json_uint64(gs_json *j, uint64_t v);
void gs_json_bool(gs_json *j, int v);
void gs_json_null(gs_json *j);
void gs_json_string(gs_json *j, const char *s);
/* A key and its value in one call: the object members summary.json and the
 * sweep tables are made of. */
void gs_json_member_number(gs_json *j, const char *key, double v);
void gs_json_member_int(gs_json *j, const char *key, long long v);
void gs_json_member_uint64(gs_json *j, const char *key, uint64_t v);
void gs_json_member_bool(gs_json *j, const char *key, int v);
void gs_json_member_string(gs_json *j, const char *key, const char *s);
/* After gs_json_key, the caller wrote the value itself (e.g. with another
 * writer, as gs_scene_write_json does). */
void gs_json_value_written(gs_json *j);

#endif
