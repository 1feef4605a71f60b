/* json_write: see json_write.h. */
#include "json_write.h"

#include <inttypes.h>
#include <math.h>
#include <string.h>

void gs_json_init(gs_json *j, FILE *f, int indent)
{
    j->f = f;
    j->indent = indent;
    j->depth = 0;
    j->count[0] = 0;
    j->inline_from = GS_JSON_MAX_DEPTH + 1;
    j->after_key = 0;
}

static void newline(gs_json *j, int depth)
{
    fputc('\n', j->f);
    for (int i = 0; i < j->indent + 2 * depth; i++) fputc(' ', j->f);
}

/* Separator and indentation before a value or key at the current depth. */
static void before_item(gs_json *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (j->depth == 0) return;
    if (j->count[j->depth]++) fputc(',', j->f);
    if (j->depth >= j->inline_from) {
        if (j->count[j->depth] > 1) fputc(' ', j->f);
    } else {
        newline(j, j->depth);
    }
}

static void container_open(gs_json *j, char c, int inline_)
{
    before_item(j);
    fputc(c, j->f);
    if (j->depth + 1 < GS_JSON_MAX_DEPTH) j->depth++;
    j->count[j->depth] = 0;
    if (inline_ && j->inline_from > j->depth) j->inline_from = j->depth;
}

static void container_close(gs_json *j, char c)
{
    int had = j->count[j->depth];
    int was_inline = j->depth >= j->inline_from;
    if (j->inline_from == j->depth) j->inline_from = GS_JSON_MAX_DEPTH + 1;
    j->depth--;
    if (had && !was_inline) newline(j, j->depth);
    fputc(c, j->f);
    if (j->depth == 0) j->count[0] = 1;
}

/* Length of the valid UTF-8 sequence at p (RFC 3629: no overlongs, no
 * surrogates, at most U+10FFFF), 0 if it is not one. */
static int utf8_valid_length(const unsigned char *p)
{
    if (p[0] < 0x80) return 1;
    int n = p[0] >= 0xf0 && p[0] <= 0xf4 ? 4 : p[0] >= 0xe0 ? 3 : p[0] >= 0xc2 && p[0] < 0xe0 ? 2 : 0;
    if (!n || p[0] > 0xf4) return 0;
    for (int i = 1; i < n; i++)
        if ((p[i] & 0xc0) != 0x80) return 0;
    if (n == 3 && ((p[0] == 0xe0 && p[1] < 0xa0) || (p[0] == 0xed && p[1] >= 0xa0))) return 0;
    if (n == 4 && ((p[0] == 0xf0 && p[1] < 0x90) || (p[0] == 0xf4 && p[1] >= 0x90))) return 0;
    return n;
}

/* A JSON string. Bytes that are not UTF-8 (a Latin-1 file name, say) become
 * U+FFFD, so the document stays valid JSON whatever the input. */
static void write_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p >= 0x80) {
            int n = utf8_valid_length(p);
            if (n == 0) {
                fputs("\ufffd", f);
            } else {
                fwrite(p, 1, (size_t)n, f);
                p += n - 1;
            }
            continue;
        }
        switch (*p) {
            case '"':
                fputs("\\\"", f);
                break;
            case '\\':
                fputs("\\\\", f);
                break;
            case '\n':
                fputs("\\n", f);
                break;
            case '\r':
                fputs("\\r", f);
                break;
            case '\t':
                fputs("\\t", f);
                break;
            default:
                if (*p < 0x20)
                    fprintf(f, "\\u%04x", *p);
                else
                    fputc(*p, f);
        }
    }
    fputc('"', f);
}

void gs_json_object_begin(gs_json *j) { container_open(j, '{', 0); }
void gs_json_object_end(gs_json *j) { container_close(j, '}'); }
void gs_json_array_begin(gs_json *j) { container_open(j, '[', 0); }
void gs_json_array_begin_inline(gs_json *j) { container_open(j, '[', 1); }
void gs_json_array_end(gs_json *j) { container_close(j, ']'); }

void gs_json_key(gs_json *j, const char *key)
{
    before_item(j);
    write_string(j->f, key);
    fputs(": ", j->f);
    j->after_key = 1;
}

void gs_json_number(gs_json *j, double v)
{
    before_item(j);
    if (!isfinite(v)) {
        fputs("null", j->f);
        return;
    }
    /* 15 significant digits: 0.1 stays 0.1, and degrees converted back from
     * radians print as the numbers the user wrote. */
    char buf[40];
    snprintf(buf, sizeof buf, "%.15g", v);
    if (!strcmp(buf, "-0")) snprintf(buf, sizeof buf, "0");
    fputs(buf, j->f);
}

void gs_json_int(gs_json *j, long long v)
{
    before_item(j);
    fprintf(j->f, "%lld", v);
}

void gs_json_uint64(gs_json *j, uint64_t v)
{
    before_item(j);
    fprintf(j->f, "%" PRIu64, v);
}

void gs_json_bool(gs_json *j, int v)
{
    before_item(j);
    fputs(v ? "true" : "false", j->f);
}

void gs_json_null(gs_json *j)
{
    before_item(j);
    fputs("null", j->f);
}

void gs_json_string(gs_json *j, const char *s)
{
    before_item(j);
    write_string(j->f, s);
}

void gs_json_value_written(gs_json *j) { j->after_key = 0; }

void gs_json_member_number(gs_json *j, const char *key, double v)
{
    gs_json_key(j, key);
    gs_json_number(j, v);
}

void gs_json_member_int(gs_json *j, const char *key, long long v)
{
    gs_json_key(j, key);
    gs_json_int(j, v);
}

void gs_json_member_uint64(gs_json *j, const char *key, uint64_t v)
{
    gs_json_key(j, key);
    gs_json_uint64(j, v);
}

void gs_json_member_bool(gs_json *j, const char *key, int v)
{
    gs_json_key(j, key);
    gs_json_bool(j, v);
}

void gs_json_member_string(gs_json *j, const char *key, const char *s)
{
    gs_json_key(j, key);
    gs_json_string(j, s);
}
