/* json_read: summary.json and the like read with jansson, then copied into
 * the small gs_json tree the plot code walks; see json_read.h. Strict on
 * purpose: a summary.json that is not valid JSON is a broken run folder, and
 * saying so early beats plotting half of it. Integers are decoded as reals
 * (a uint64 seed would overflow jansson's json_int_t). */
#define _POSIX_C_SOURCE 200809L
#include "json_read.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define JSON_DEPTH_MAX 64
#define JSON_MAX_BYTES (64L << 20) /* summary.json is a few KB */

static char *dup_bytes(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d) return NULL;
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

/* Copies j into v; -1 (v partly filled, freed by the caller) on failure. */
static int convert(const json_t *j, gs_json *v, int depth, const char *file, gs_error *err)
{
    memset(v, 0, sizeof *v);
    if (depth > JSON_DEPTH_MAX)
        return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "invalid JSON: nested more than %d levels",
                            JSON_DEPTH_MAX);
    switch (json_typeof(j)) {
        case JSON_NULL:
            v->type = GS_JSON_NULL;
            return 0;
        case JSON_TRUE:
            v->type = GS_JSON_TRUE;
            return 0;
        case JSON_FALSE:
            v->type = GS_JSON_FALSE;
            return 0;
        case JSON_INTEGER:
        case JSON_REAL:
            v->type = GS_JSON_NUMBER;
            v->number = json_number_value(j);
            if (!isfinite(v->number))
                return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "invalid JSON: a number out of range");
            return 0;
        case JSON_STRING:
            v->type = GS_JSON_STRING;
            if (memchr(json_string_value(j), '\0', json_string_length(j)))
                return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "invalid JSON: \\u0000 in a string");
            v->string = dup_bytes(json_string_value(j), json_string_length(j));
            return v->string ? 0 : gs_error_set(err, GS_ERR_INTERNAL, file, 0, NULL, "out of memory");
        case JSON_ARRAY: {
            v->type = GS_JSON_ARRAY;
            size_t n = json_array_size(j);
            if (n > 100000000) return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "invalid JSON: array too long");
            v->items = calloc(n ? n : 1, sizeof *v->items);
            if (!v->items) return gs_error_set(err, GS_ERR_INTERNAL, file, 0, NULL, "out of memory");
            for (size_t i = 0; i < n; i++) {
                v->n = (int)i + 1;
                if (convert(json_array_get(j, i), &v->items[i], depth + 1, file, err)) return -1;
            }
            v->n = (int)n;
            return 0;
        }
        case JSON_OBJECT: {
            v->type = GS_JSON_OBJECT;
            size_t n = json_object_size(j), i = 0;
            v->items = calloc(n ? n : 1, sizeof *v->items);
            v->keys = calloc(n ? n : 1, sizeof *v->keys);
            if (!v->items || !v->keys) return gs_error_set(err, GS_ERR_INTERNAL, file, 0, NULL, "out of memory");
            const char *key;
            json_t *val;
            /* jansson keeps insertion order (since 2.8): the file's order. */
            json_object_foreach((json_t *)j, key, val)
            {
                v->n = (int)i + 1;
                v->keys[i] = strdup(key);
                if (!v->keys[i]) return gs_error_set(err, GS_ERR_INTERNAL, file, 0, NULL, "out of memory");
                if (convert(val, &v->items[i], depth + 1, file, err)) return -1;
                i++;
            }
            v->n = (int)i;
            return 0;
        }
    }
    return gs_error_set(err, GS_ERR_INPUT, file, 0, NULL, "invalid JSON");
}

int gs_json_parse(const char *text, size_t len, const char *file, gs_json *out, gs_error *err)
{
    memset(out, 0, sizeof *out);
    json_error_t je;
    json_t *j = json_loadb(text, len, JSON_DECODE_ANY | JSON_REJECT_DUPLICATES | JSON_DECODE_INT_AS_REAL, &je);
    if (!j) return gs_error_set(err, GS_ERR_INPUT, file, je.line > 0 ? je.line : 1, NULL, "invalid JSON: %s", je.text);
    int rc = convert(j, out, 0, file, err);
    json_decref(j);
    if (rc) gs_json_free(out);
    return rc;
}

int gs_json_load(const char *path, gs_json *out, gs_error *err)
{
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "rb");
    if (!f) return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot open: %s", strerror(errno));
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n == cap) {
            if (cap >= (size_t)JSON_MAX_BYTES) {
                free(buf);
                fclose(f);
                return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "larger than %ld MiB", JSON_MAX_BYTES >> 20);
            }
            cap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                return gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL, "out of memory");
            }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(f), e = errno;
    fclose(f);
    if (bad) {
        free(buf);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "read error: %s", strerror(e));
    }
    int rc = gs_json_parse(buf, n, path, out, err);
    free(buf);
    return rc;
}

void gs_json_free(gs_json *v)
{
    if (!v) return;
    for (int i = 0; i < v->n; i++) {
        gs_json_free(&v->items[i]);
        if (v->keys) free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->string);
    memset(v, 0, sizeof *v);
}

const gs_json *gs_json_get(const gs_json *v, const char *key)
{
    if (!v || v->type != GS_JSON_OBJECT) return NULL;
    for (int i = 0; i < v->n; i++)
        if (v->keys[i] && !strcmp(v->keys[i], key)) return &v->items[i];
    return NULL;
}

double gs_json_get_number(const gs_json *v, const char *key, double fallback)
{
    const gs_json *m = gs_json_get(v, key);
    return (m && m->type == GS_JSON_NUMBER) ? m->number : fallback;
}
