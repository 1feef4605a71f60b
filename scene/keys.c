/* keys: see keys.h. */
#include "keys.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../sim/constants.h"
#include "../sim/control.h"
#include "key_docs.h"

int gs_key_error(gs_error *err, const gs_ynode *n, const char *key, const char *fmt, ...)
{
    char msg[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return gs_error_set(err, GS_ERR_INPUT, n ? n->origin : NULL, n ? n->line : 0, key, "%s", msg);
}

/* YAML's own spellings of infinity and not-a-number. */
static int is_yaml_nonfinite(const char *t)
{
    if (*t == '+' || *t == '-') t++;
    static const char *const words[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN", NULL};
    for (int i = 0; words[i]; i++)
        if (!strcmp(t, words[i])) return 1;
    return 0;
}

/* What a plain scalar reads as in YAML (1.2 core schema): a number or a
 * boolean, else a string. */
static int scalar_is_number(const char *t)
{
    if (is_yaml_nonfinite(t)) return 1;
    char *end;
    strtod(t, &end);
    return end != t && !*end && t[0] != ' ' && t[0] != '\t';
}

static int scalar_is_bool(const char *t)
{
    static const char *const words[] = {"true", "True", "TRUE", "false", "False", "FALSE", NULL};
    for (int i = 0; words[i]; i++)
        if (!strcmp(t, words[i])) return 1;
    return 0;
}

/* The YAML type of n, with the value when it is short, for "expected X, got
 * Y" messages: a user who wrote "schedule: 20" is told it is the number 20. */
static const char *kind_name(const gs_ynode *n, char *buf, size_t size)
{
    if (n->kind == GS_YNODE_MAP) return "a mapping (a section of key: value pairs)";
    if (n->kind == GS_YNODE_SEQ) return "a sequence (a list)";
    if (gs_ynode_is_null(n)) return "nothing (empty value)";
    const char *what = n->quoted                   ? "the quoted string"
                       : scalar_is_number(n->text) ? "the number"
                       : scalar_is_bool(n->text)   ? "the boolean"
                                                   : "the string";
    if (strlen(n->text) > 40)
        snprintf(buf, size, "%s '%.37s...'", what, n->text);
    else if (n->quoted || !strcmp(what, "the string"))
        snprintf(buf, size, "%s '%s'", what, n->text);
    else
        snprintf(buf, size, "%s %s", what, n->text);
    return buf;
}

int gs_key_number(const gs_ynode *n, const char *key, double *out, gs_error *err)
{
    char kb[80];
    if (n->kind == GS_YNODE_SCALAR && n->quoted && scalar_is_number(n->text))
        return gs_key_error(err, n, key, "expected a number, got %s (write it without quotes)",
                            kind_name(n, kb, sizeof kb));
    if (n->kind != GS_YNODE_SCALAR || n->quoted || gs_ynode_is_null(n))
        return gs_key_error(err, n, key, "expected a number, got %s", kind_name(n, kb, sizeof kb));
    const char *t = n->text;
    if (is_yaml_nonfinite(t)) return gs_key_error(err, n, key, "must be a finite number, got '%s'", t);
    char *end;
    errno = 0;
    double v = strtod(t, &end);
    if (end == t || *end || (t[0] == ' ' || t[0] == '\t'))
        return gs_key_error(err, n, key, "expected a number, got %s", kind_name(n, kb, sizeof kb));
    /* ERANGE is also set on underflow (1e-308 is a subnormal, or 0): only an
     * overflow to infinity is "not finite". */
    if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
        return gs_key_error(err, n, key, "must be a finite number, got '%s'", t);
    *out = v;
    return 0;
}

static int parse_int64(const gs_ynode *n, const char *key, long long *out, gs_error *err)
{
    char kb[80];
    if (n->kind != GS_YNODE_SCALAR || n->quoted || gs_ynode_is_null(n))
        return gs_key_error(err, n, key, "expected an integer, got %s", kind_name(n, kb, sizeof kb));
    char *end;
    errno = 0;
    long long v = strtoll(n->text, &end, 10);
    if (end == n->text || *end || errno == ERANGE)
        return gs_key_error(err, n, key, "expected an integer, got %s", kind_name(n, kb, sizeof kb));
    *out = v;
    return 0;
}

static int parse_uint64(const gs_ynode *n, const char *key, uint64_t *out, gs_error *err)
{
    char kb[80];
    if (n->kind != GS_YNODE_SCALAR || n->quoted || gs_ynode_is_null(n))
        return gs_key_error(err, n, key, "expected a non-negative integer, got %s", kind_name(n, kb, sizeof kb));
    const char *t = n->text;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(t, &end, 10);
    if (t[0] < '0' || t[0] > '9' || *end || errno == ERANGE)
        return gs_key_error(err, n, key, "expected a non-negative integer below 2^64, got '%s'", t);
    *out = (uint64_t)v;
    return 0;
}

static int parse_bool(const gs_ynode *n, const char *key, int *out, gs_error *err)
{
    char kb[80];
    static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON", NULL};
    static const char *const no[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF", NULL};
    if (n->kind == GS_YNODE_SCALAR && !n->quoted) {
        for (int i = 0; yes[i]; i++)
            if (!strcmp(n->text, yes[i])) return *out = 1, 0;
        for (int i = 0; no[i]; i++)
            if (!strcmp(n->text, no[i])) return *out = 0, 0;
        if (!gs_ynode_is_null(n))
            return gs_key_error(err, n, key, "expected true or false, got %s", kind_name(n, kb, sizeof kb));
    }
    return gs_key_error(err, n, key, "expected true or false, got %s", kind_name(n, kb, sizeof kb));
}

static int parse_string(const gs_ynode *n, const char *key, const char **out, gs_error *err)
{
    char kb[80];
    if (n->kind != GS_YNODE_SCALAR || gs_ynode_is_null(n))
        return gs_key_error(err, n, key, "expected a string, got %s", kind_name(n, kb, sizeof kb));
    *out = n->text;
    return 0;
}

void gs_choices_list(const char *const *choices, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; choices[i] && used < size; i++)
        used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? "|" : "", choices[i]);
}

static int find_choice(const gs_ynode *n, const char *key, const char *const *choices, gs_error *err)
{
    const char *s = "";
    if (parse_string(n, key, &s, err)) return -1;
    for (int i = 0; choices[i]; i++)
        if (!strcmp(s, choices[i])) return i;
    char list[256];
    gs_choices_list(choices, list, sizeof list);
    gs_key_error(err, n, key, "must be one of %s, got '%s'", list, s);
    return -1;
}

int gs_key_range(const gs_ynode *n, const char *key, double v, double min, double max, unsigned flags, gs_error *err)
{
    if (min == 0 && max == 0) return 0;
    int lo_bad = (flags & GS_KEY_MIN_OPEN) ? v <= min : v < min;
    int hi_bad = (flags & GS_KEY_MAX_OPEN) ? v >= max : v > max;
    if (lo_bad || hi_bad) {
        /* The ends written as docs/scenes.md writes them (key_docs.c). */
        char lo[64], hi[64];
        gs_key_number_text(min, 0, lo, sizeof lo);
        gs_key_number_text(max, 0, hi, sizeof hi);
        return gs_key_error(err, n, key, "must be in %c%s, %s%c, got %.10g", (flags & GS_KEY_MIN_OPEN) ? '(' : '[', lo,
                            hi, (flags & GS_KEY_MAX_OPEN) ? ')' : ']', v);
    }
    return 0;
}

void gs_path_relative_to(const char *base_file, const char *rel, char *out, size_t size)
{
    const char *slash = strrchr(base_file, '/');
    if (rel[0] == '/' || !strcmp(base_file, "--set") || !slash)
        snprintf(out, size, "%s", rel);
    else
        snprintf(out, size, "%.*s/%s", (int)(slash - base_file), base_file, rel);
}

void gs_path_stem(const char *path, char *out, size_t size)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    size_t len = strlen(base);
    if (len > 5 && !strcmp(base + len - 5, ".yaml"))
        len -= 5;
    else if (len > 4 && !strcmp(base + len - 4, ".yml"))
        len -= 4;
    if (len >= size) len = size - 1;
    memcpy(out, base, len);
    out[len] = '\0';
}

/* [[t_s, rudder_deg], ...], times increasing, into a gs_control_desc. */
static int parse_schedule(const gs_ynode *n, const char *key, gs_control_desc *c, gs_error *err)
{
    char kb[80];
    if (n->kind != GS_YNODE_SEQ)
        return gs_key_error(err, n, key, "expected a list of [t_s, rudder_deg] pairs, got %s",
                            kind_name(n, kb, sizeof kb));
    if (n->n < 1) return gs_key_error(err, n, key, "the schedule is empty");
    if (n->n > GS_SCHEDULE_MAX)
        return gs_key_error(err, n, key, "at most %d schedule entries, got %d", GS_SCHEDULE_MAX, n->n);
    for (int i = 0; i < n->n; i++) {
        const gs_ynode *e = n->items[i];
        char ekey[160];
        snprintf(ekey, sizeof ekey, "%.120s[%d]", key, i);
        if (e->kind == GS_YNODE_SEQ && e->n != 2)
            return gs_key_error(err, e, ekey, "expected a pair [t_s, rudder_deg], got a sequence of %d item%s", e->n,
                                e->n == 1 ? "" : "s");
        if (e->kind != GS_YNODE_SEQ)
            return gs_key_error(err, e, ekey, "expected a pair [t_s, rudder_deg], got %s", kind_name(e, kb, sizeof kb));
        double t = 0, deg = 0;
        if (gs_key_number(e->items[0], ekey, &t, err) || gs_key_number(e->items[1], ekey, &deg, err)) return -1;
        if (t < 0) return gs_key_error(err, e, ekey, "time must be >= 0, got %.10g", t);
        if (i > 0 && t <= c->schedule[i - 1].t_s)
            return gs_key_error(err, e, ekey, "times must increase (%g after %g)", t, c->schedule[i - 1].t_s);
        if (gs_key_range(e, ekey, deg, -90, 90, 0, err)) return -1;
        c->schedule[i].t_s = t;
        c->schedule[i].rudder_rad = deg * GS_DEG;
    }
    c->schedule_len = n->n;
    return 0;
}

static int apply_value(const gs_key_spec *s, const gs_ynode *n, const char *key, void *base, gs_error *err)
{
    char *dst = (char *)base + s->offset;
    switch (s->type) {
        case GS_KEY_NUMBER: {
            double v = 0;
            if (gs_key_number(n, key, &v, err) || gs_key_range(n, key, v, s->min, s->max, s->flags, err)) return -1;
            *(double *)dst = v * (s->scale != 0 ? s->scale : 1.0);
            return 0;
        }
        case GS_KEY_INT: {
            long long v = 0;
            if (parse_int64(n, key, &v, err)) return -1;
            if (gs_key_range(n, key, (double)v, s->min, s->max, s->flags, err)) return -1;
            if ((s->flags & GS_KEY_EVEN) && v % 2)
                return gs_key_error(err, n, key, "must be even (video encoders need it), got %lld", v);
            *(int *)dst = (int)v;
            return 0;
        }
        case GS_KEY_UINT64:
            return parse_uint64(n, key, (uint64_t *)(void *)dst, err);
        case GS_KEY_BOOL:
        case GS_KEY_BOOL_OFF:
        case GS_KEY_BOOL_TRI: {
            int v = 0;
            if (parse_bool(n, key, &v, err)) return -1;
            *(int *)dst = s->type == GS_KEY_BOOL ? v : s->type == GS_KEY_BOOL_OFF ? !v : (v ? 1 : -1);
            return 0;
        }
        case GS_KEY_ENUM: {
            int i = find_choice(n, key, s->choices, err);
            if (i < 0) return -1;
            *(int *)dst = i;
            return 0;
        }
        case GS_KEY_CHOICE:
        case GS_KEY_STRING:
        case GS_KEY_PATH: {
            const char *str = "";
            if (s->type == GS_KEY_CHOICE) {
                int i = find_choice(n, key, s->choices, err);
                if (i < 0) return -1;
                str = s->choices[i];
            } else if (parse_string(n, key, &str, err)) {
                return -1;
            }
            char buf[1024];
            if (s->type == GS_KEY_PATH)
                gs_path_relative_to(n->origin, str, buf, sizeof buf);
            else
                snprintf(buf, sizeof buf, "%s", str);
            if (strlen(buf) >= s->size)
                return gs_key_error(err, n, key, "too long (at most %zu characters)", s->size - 1);
            memcpy(dst, buf, strlen(buf) + 1);
            return 0;
        }
        case GS_KEY_SCHEDULE:
            return parse_schedule(n, key, (gs_control_desc *)(void *)dst, err);
        case GS_KEY_SECTION:
        case GS_KEY_SKIP:
            return 0;
    }
    return 0;
}

/* Levenshtein distance, for "did you mean". */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 63 || lb > 63) return 99;
    int row[64];
    for (int j = 0; j <= lb; j++) row[j] = j;
    for (int i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = i;
        for (int j = 1; j <= lb; j++) {
            int up = row[j];
            int best = diag + (a[i - 1] != b[j - 1]);
            if (row[j] + 1 < best) best = row[j] + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

static const char *leaf(const char *name)
{
    const char *dot = strrchr(name, '.');
    return dot ? dot + 1 : name;
}

/* The known key closest to an unknown one: same section first, else the
 * same leaf name in another section (sea.speed_m_s -> current.speed_m_s). */
static const gs_key_spec *closest(const gs_keys_desc *d, const char *rel, const char *parent)
{
    const gs_key_spec *best = NULL;
    int best_d = 99;
    size_t plen = strlen(parent);
    for (int i = 0; i < d->nspecs; i++) {
        const char *name = d->specs[i].name;
        if (strncmp(name, parent, plen) || strchr(name + plen, '.')) continue;
        int dist = edit_distance(leaf(rel), name + plen);
        if (dist < best_d) best_d = dist, best = &d->specs[i];
    }
    int limit = (int)strlen(leaf(rel)) / 3;
    if (best && best_d <= (limit > 2 ? limit : 2)) return best;
    /* The name without its unit: "mass" for "mass_kg". */
    size_t llen = strlen(leaf(rel));
    for (int i = 0; i < d->nspecs; i++) {
        const char *name = d->specs[i].name;
        if (strncmp(name, parent, plen) || strchr(name + plen, '.')) continue;
        if (!strncmp(name + plen, leaf(rel), llen) && name[plen + llen] == '_') return &d->specs[i];
    }
    for (int i = 0; i < d->nspecs; i++)
        if (!strcmp(leaf(d->specs[i].name), leaf(rel))) return &d->specs[i];
    return NULL;
}

static int apply_map(const gs_keys_desc *d, const gs_ynode *map, const char *parent, gs_error *err)
{
    char kb[80];
    for (int i = 0; i < map->n; i++) {
        char rel[256], full[400];
        snprintf(rel, sizeof rel, "%s%s", parent, map->keys[i]);
        snprintf(full, sizeof full, "%s%s", d->prefix ? d->prefix : "", rel);
        const gs_key_spec *s = NULL;
        for (int k = 0; k < d->nspecs && !s; k++)
            if (!strcmp(d->specs[k].name, rel)) s = &d->specs[k];
        if (!s) {
            const gs_key_spec *near = closest(d, rel, parent);
            char hint[200] = "";
            if (near) snprintf(hint, sizeof hint, " (did you mean %s%s?)", d->prefix ? d->prefix : "", near->name);
            return gs_error_set(err, GS_ERR_INPUT, map->items[i]->origin, map->key_lines[i], full, "unknown key%s",
                                hint);
        }
        const gs_ynode *v = map->items[i];
        if (s->type == GS_KEY_SECTION) {
            if (v->kind != GS_YNODE_MAP) {
                if (gs_ynode_is_null(v)) continue; /* "render:" with nothing below */
                return gs_key_error(err, v, full, "expected a section of keys, got %s", kind_name(v, kb, sizeof kb));
            }
            char sub[260];
            snprintf(sub, sizeof sub, "%s.", rel);
            if (apply_map(d, v, sub, err)) return -1;
            continue;
        }
        if (apply_value(s, v, full, d->base, err)) return -1;
    }
    return 0;
}

int gs_keys_apply(const gs_keys_desc *d, const gs_ynode *map, gs_error *err)
{
    char kb[80];
    if (map->kind != GS_YNODE_MAP) {
        if (gs_ynode_is_null(map)) return 0;
        char key[128] = "";
        if (d->prefix) snprintf(key, sizeof key, "%.*s", (int)strcspn(d->prefix, "."), d->prefix);
        return gs_key_error(err, map, key[0] ? key : NULL, "expected a section of keys, got %s",
                            kind_name(map, kb, sizeof kb));
    }
    return apply_map(d, map, "", err);
}

static void write_value(const gs_key_spec *s, const void *base, gs_json *j)
{
    const char *src = (const char *)base + s->offset;
    switch (s->type) {
        case GS_KEY_NUMBER:
            gs_json_number(j, *(const double *)(const void *)src / (s->scale != 0 ? s->scale : 1.0));
            break;
        case GS_KEY_INT:
            gs_json_int(j, *(const int *)(const void *)src);
            break;
        case GS_KEY_UINT64:
            gs_json_uint64(j, *(const uint64_t *)(const void *)src);
            break;
        case GS_KEY_BOOL:
            gs_json_bool(j, *(const int *)(const void *)src != 0);
            break;
        case GS_KEY_BOOL_OFF:
            gs_json_bool(j, *(const int *)(const void *)src == 0);
            break;
        case GS_KEY_BOOL_TRI:
            gs_json_bool(j, *(const int *)(const void *)src != -1);
            break;
        case GS_KEY_ENUM: {
            int i = *(const int *)(const void *)src, n = 0;
            while (s->choices[n]) n++;
            if (i >= 0 && i < n)
                gs_json_string(j, s->choices[i]);
            else
                gs_json_null(j);
            break;
        }
        case GS_KEY_CHOICE:
        case GS_KEY_STRING:
        case GS_KEY_PATH:
            if (src[0])
                gs_json_string(j, src);
            else
                gs_json_null(j);
            break;
        case GS_KEY_SCHEDULE: {
            const gs_control_desc *c = (const gs_control_desc *)(const void *)src;
            gs_json_array_begin_inline(j);
            for (int i = 0; i < c->schedule_len; i++) {
                gs_json_array_begin_inline(j);
                gs_json_number(j, c->schedule[i].t_s);
                gs_json_number(j, c->schedule[i].rudder_rad / GS_DEG);
                gs_json_array_end(j);
            }
            gs_json_array_end(j);
            break;
        }
        case GS_KEY_SECTION:
        case GS_KEY_SKIP:
            break;
    }
}

void gs_keys_write_members(const gs_keys_desc *d, gs_json *j, const char *parent)
{
    char pre[200];
    snprintf(pre, sizeof pre, "%s%s", parent, parent[0] ? "." : "");
    size_t plen = strlen(pre);
    for (int i = 0; i < d->nspecs; i++) {
        const gs_key_spec *s = &d->specs[i];
        if (strncmp(s->name, pre, plen) || strchr(s->name + plen, '.')) continue;
        if (s->type == GS_KEY_SKIP || (s->flags & GS_KEY_NO_JSON)) continue;
        gs_json_key(j, s->name + plen);
        if (s->type == GS_KEY_SECTION) {
            gs_json_object_begin(j);
            gs_keys_write_members(d, j, s->name);
            gs_json_object_end(j);
        } else {
            write_value(s, d->base, j);
        }
    }
}

int gs_keys_write_member(const gs_keys_desc *d, gs_json *j, const char *name)
{
    for (int i = 0; i < d->nspecs; i++) {
        const gs_key_spec *s = &d->specs[i];
        if (strcmp(s->name, name) || s->type == GS_KEY_SECTION || s->type == GS_KEY_SKIP) continue;
        gs_json_key(j, leaf(s->name));
        write_value(s, d->base, j);
        return 0;
    }
    return -1;
}
