/* json_read: strict JSON (RFC 8259, read by jansson) into a small tree, for
 * the summary.json files glidesim writes: objects, arrays, numbers, strings,
 * true/false/null. Errors name the line. */
#ifndef GS_JSON_READ_H
#define GS_JSON_READ_H

#include <stddef.h>

#include "error.h"

typedef enum gs_json_type {
    GS_JSON_NULL = 0,
    GS_JSON_FALSE,
    GS_JSON_TRUE,
    GS_JSON_NUMBER,
    GS_JSON_STRING,
    GS_JSON_ARRAY,
    GS_JSON_OBJECT
} gs_json_type;

typedef struct gs_json {
    gs_json_type type;
    double number;
    char *string; /* STRING: UTF-8, NUL-terminated */
    int n;        /* ARRAY / OBJECT: number of items */
    struct gs_json *items;
    char **keys; /* OBJECT: key of each item */
} gs_json;

/* Parses text[0..len). On error returns -1 and err names file (as given, for
 * the message) and line. */
int gs_json_parse(const char *text, size_t len, const char *file, gs_json *out, gs_error *err);
int gs_json_load(const char *path, gs_json *out, gs_error *err);
void gs_json_free(gs_json *v);

/* Member of an object, NULL if v is not an object or has no such key. */
const gs_json *gs_json_get(const gs_json *v, const char *key);
/* Number member, or fallback when missing or not a number. */
double gs_json_get_number(const gs_json *v, const char *key, double fallback);

#endif
