/* json_read: recursive-descent JSON parser; see json_read.h. Strict on
 * purpose: a summary.json that is not valid JSON is a broken run folder, and
 * saying so early beats plotting half of it. */
#include "json_read.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define JSON_DEPTH_MAX 64

typedef struct json_parser {
    const char *p, *end;
    const char *file;
    int line;
    gs_error *err;
} json_parser;

static int fail(json_parser *ps, const char *what)
{
    return gs_error_set(ps->err, GS_ERR_INPUT, ps->file, ps->line, NULL, "invalid JSON: %s", what);
}

static void skip_ws(json_parser *ps)
{
    while (ps->p < ps->end) {
        char c = *ps->p;
        if (c == '\n')
            ps->line++;
        else if (c != ' ' && c != '\t' && c != '\r')
            return;
        ps->p++;
    }
}

static int parse_value(json_parser *ps, gs_json *v, int depth);

static void put_utf8(char *buf, size_t *n, unsigned cp)
{
    if (cp < 0x80)
        buf[(*n)++] = (char)cp;
    else if (cp < 0x800) {
        buf[(*n)++] = (char)(0xC0 | (cp >> 6));
        buf[(*n)++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        buf[(*n)++] = (char)(0xE0 | (cp >> 12));
        buf[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        buf[(*n)++] = (char)(0x80 | (cp & 0x3F));
    } else {
        buf[(*n)++] = (char)(0xF0 | (cp >> 18));
        buf[(*n)++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        buf[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        buf[(*n)++] = (char)(0x80 | (cp & 0x3F));
    }
}

static int hex4(json_parser *ps, unsigned *out)
{
    if (ps->end - ps->p < 4) return fail(ps, "short \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; i++) {
        char c = *ps->p++;
        v <<= 4;
        if (c >= '0' && c <= '9')
            v |= (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f')
            v |= (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F')
            v |= (unsigned)(c - 'A' + 10);
        else
            return fail(ps, "bad hex digit in \\u escape");
    }
    *out = v;
    return 0;
}

static int parse_escape(json_parser *ps, char *buf, size_t *n)
{
    if (ps->p >= ps->end) return fail(ps, "unterminated string");
    char c = *ps->p++;
    switch (c) {
        case '"':
            buf[(*n)++] = '"';
            return 0;
        case '\\':
            buf[(*n)++] = '\\';
            return 0;
        case '/':
            buf[(*n)++] = '/';
            return 0;
        case 'b':
            buf[(*n)++] = '\b';
            return 0;
        case 'f':
            buf[(*n)++] = '\f';
            return 0;
        case 'n':
            buf[(*n)++] = '\n';
            return 0;
        case 'r':
            buf[(*n)++] = '\r';
            return 0;
        case 't':
            buf[(*n)++] = '\t';
            return 0;
        case 'u':
            break;
        default:
            return fail(ps, "unknown escape in string");
    }
    unsigned cp;
    if (hex4(ps, &cp)) return -1;
    if (cp >= 0xD800 && cp < 0xDC00) {
        unsigned lo;
        if (ps->end - ps->p < 2 || ps->p[0] != '\\' || ps->p[1] != 'u')
            return fail(ps, "unpaired surrogate in \\u escape");
        ps->p += 2;
        if (hex4(ps, &lo)) return -1;
        if (lo < 0xDC00 || lo > 0xDFFF) return fail(ps, "unpaired surrogate in \\u escape");
        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
        return fail(ps, "unpaired surrogate in \\u escape");
    }
    put_utf8(buf, n, cp);
    return 0;
}

/* The escaped form is never shorter than the decoded one, so the raw length
 * bounds the buffer. */
static int parse_string(json_parser *ps, char **out)
{
    ps->p++; /* opening quote */
    const char *q = ps->p;
    while (q < ps->end && *q != '"') q += (*q == '\\') ? 2 : 1;
    if (q >= ps->end) return fail(ps, "unterminated string");
    char *buf = malloc((size_t)(q - ps->p) + 1);
    if (!buf) return fail(ps, "out of memory");
    size_t n = 0;
    while (*ps->p != '"') {
        unsigned char c = (unsigned char)*ps->p;
        if (c < 0x20) {
            free(buf);
            return fail(ps, "control character in string");
        }
        ps->p++;
        if (c == '\\') {
            if (parse_escape(ps, buf, &n)) {
                free(buf);
                return -1;
            }
        } else {
            buf[n++] = (char)c;
        }
    }
    ps->p++;
    buf[n] = '\0';
    *out = buf;
    return 0;
}

static int parse_number(json_parser *ps, gs_json *v)
{
    const char *s = ps->p;
    if (s < ps->end && *s == '-') s++;
    if (s >= ps->end) return fail(ps, "bad number");
    if (*s == '0')
        s++;
    else if (*s >= '1' && *s <= '9')
        while (s < ps->end && *s >= '0' && *s <= '9') s++;
    else
        return fail(ps, "bad number");
    if (s < ps->end && *s == '.') {
        s++;
        if (s >= ps->end || *s < '0' || *s > '9') return fail(ps, "bad number");
        while (s < ps->end && *s >= '0' && *s <= '9') s++;
    }
    if (s < ps->end && (*s == 'e' || *s == 'E')) {
        s++;
        if (s < ps->end && (*s == '+' || *s == '-')) s++;
        if (s >= ps->end || *s < '0' || *s > '9') return fail(ps, "bad number");
        while (s < ps->end && *s >= '0' && *s <= '9') s++;
    }
    char tmp[64];
    size_t len = (size_t)(s - ps->p);
    if (len >= sizeof tmp) return fail(ps, "number too long");
    memcpy(tmp, ps->p, len);
    tmp[len] = '\0';
    errno = 0;
    v->type = GS_JSON_NUMBER;
    v->number = strtod(tmp, NULL);
    ps->p = s;
    return 0;
}

static int parse_literal(json_parser *ps, const char *word, gs_json_type type, gs_json *v)
{
    size_t len = strlen(word);
    if ((size_t)(ps->end - ps->p) < len || memcmp(ps->p, word, len) != 0) return fail(ps, "unexpected character");
    ps->p += len;
    v->type = type;
    return 0;
}

/* Appends a slot to an array/object; returns it zeroed. */
static gs_json *grow(json_parser *ps, gs_json *v, int *cap)
{
    if (v->n == *cap) {
        int nc = *cap ? 2 * *cap : 8;
        gs_json *items = realloc(v->items, (size_t)nc * sizeof *items);
        if (!items) {
            fail(ps, "out of memory");
            return NULL;
        }
        v->items = items;
        if (v->type == GS_JSON_OBJECT) {
            char **keys = realloc(v->keys, (size_t)nc * sizeof *keys);
            if (!keys) {
                fail(ps, "out of memory");
                return NULL;
            }
            v->keys = keys;
        }
        *cap = nc;
    }
    gs_json *slot = &v->items[v->n];
    memset(slot, 0, sizeof *slot);
    if (v->type == GS_JSON_OBJECT) v->keys[v->n] = NULL;
    v->n++;
    return slot;
}

static int parse_container(json_parser *ps, gs_json *v, int depth, int object)
{
    char close = object ? '}' : ']';
    v->type = object ? GS_JSON_OBJECT : GS_JSON_ARRAY;
    int cap = 0;
    ps->p++;
    skip_ws(ps);
    if (ps->p < ps->end && *ps->p == close) {
        ps->p++;
        return 0;
    }
    for (;;) {
        skip_ws(ps);
        gs_json *slot = grow(ps, v, &cap);
        if (!slot) return -1;
        if (object) {
            if (ps->p >= ps->end || *ps->p != '"') return fail(ps, "expected a string key");
            if (parse_string(ps, &v->keys[v->n - 1])) return -1;
            skip_ws(ps);
            if (ps->p >= ps->end || *ps->p != ':') return fail(ps, "expected ':' after key");
            ps->p++;
            skip_ws(ps);
        }
        if (parse_value(ps, slot, depth + 1)) return -1;
        skip_ws(ps);
        if (ps->p >= ps->end) return fail(ps, object ? "unterminated object" : "unterminated array");
        if (*ps->p == ',') {
            ps->p++;
            continue;
        }
        if (*ps->p == close) {
            ps->p++;
            return 0;
        }
        return fail(ps, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static int parse_value(json_parser *ps, gs_json *v, int depth)
{
    if (depth > JSON_DEPTH_MAX) return fail(ps, "nested too deeply");
    skip_ws(ps);
    if (ps->p >= ps->end) return fail(ps, "unexpected end of input");
    switch (*ps->p) {
        case '{':
            return parse_container(ps, v, depth, 1);
        case '[':
            return parse_container(ps, v, depth, 0);
        case '"':
            v->type = GS_JSON_STRING;
            return parse_string(ps, &v->string);
        case 't':
            return parse_literal(ps, "true", GS_JSON_TRUE, v);
        case 'f':
            return parse_literal(ps, "false", GS_JSON_FALSE, v);
        case 'n':
            return parse_literal(ps, "null", GS_JSON_NULL, v);
        default:
            return parse_number(ps, v);
    }
}

int gs_json_parse(const char *text, size_t len, const char *file, gs_json *out, gs_error *err)
{
    json_parser ps = {text, text + len, file, 1, err};
    memset(out, 0, sizeof *out);
    if (parse_value(&ps, out, 0) == 0) {
        skip_ws(&ps);
        if (ps.p == ps.end) return 0;
        fail(&ps, "trailing characters after the value");
    }
    gs_json_free(out);
    return -1;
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
            cap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, cap);
            if (!nb) {
                free(buf);
                fclose(f);
                return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "out of memory");
            }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "read error");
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
