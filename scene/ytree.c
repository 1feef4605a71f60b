/* ytree: libyaml's document API turned into gs_ynode trees; see ytree.h. */
#define _POSIX_C_SOURCE 200809L
#include "ytree.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#include "yaml_bounds.h"

/* Deep enough for any scene; also stops alias bombs ("billion laughs"). */
#define YTREE_MAX_DEPTH 32
#define YTREE_MAX_NODES 100000

static char *dup_str(const char *s, size_t len)
{
    char *d = malloc(len + 1);
    if (!d) return NULL;
    memcpy(d, s, len);
    d[len] = '\0';
    return d;
}

static gs_ynode *node_new(gs_ynode_kind kind, const char *origin, int line)
{
    gs_ynode *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->kind = kind;
    n->line = line;
    n->origin = dup_str(origin, strlen(origin));
    if (!n->origin) {
        free(n);
        return NULL;
    }
    return n;
}

void gs_ytree_free(gs_ynode *node)
{
    if (!node) return;
    for (int i = 0; i < node->n; i++) {
        gs_ytree_free(node->items[i]);
        if (node->keys) free(node->keys[i]);
    }
    free(node->items);
    free(node->keys);
    free(node->key_lines);
    free(node->text);
    free(node->origin);
    free(node);
}

/* Appends a child (key NULL for sequences); takes ownership of child. */
static int node_append(gs_ynode *parent, const char *key, int key_line, gs_ynode *child)
{
    if (parent->n == parent->cap) {
        int cap = parent->cap ? parent->cap * 2 : 8;
        gs_ynode **items = realloc(parent->items, (size_t)cap * sizeof *items);
        if (!items) return -1;
        parent->items = items;
        if (parent->kind == GS_YNODE_MAP) {
            char **keys = realloc(parent->keys, (size_t)cap * sizeof *keys);
            if (!keys) return -1;
            parent->keys = keys;
            int *lines = realloc(parent->key_lines, (size_t)cap * sizeof *lines);
            if (!lines) return -1;
            parent->key_lines = lines;
        }
        parent->cap = cap;
    }
    if (parent->kind == GS_YNODE_MAP) {
        parent->keys[parent->n] = dup_str(key, strlen(key));
        if (!parent->keys[parent->n]) return -1;
        parent->key_lines[parent->n] = key_line;
    }
    parent->items[parent->n++] = child;
    return 0;
}

typedef struct convert_ctx {
    yaml_document_t *doc;
    const char *origin;
    int from_set; /* lines are meaningless for --set values */
    long nodes;
    gs_error *err;
} convert_ctx;

static int mark_line(const convert_ctx *c, yaml_mark_t m) { return c->from_set ? 0 : (int)m.line + 1; }

static gs_ynode *convert(convert_ctx *c, yaml_node_t *yn, int depth, const char *path)
{
    if (depth > YTREE_MAX_DEPTH || ++c->nodes > YTREE_MAX_NODES) {
        gs_error_set(c->err, GS_ERR_INPUT, c->origin, mark_line(c, yn->start_mark), NULL,
                     "YAML nested too deeply or too large");
        return NULL;
    }
    int line = mark_line(c, yn->start_mark);
    if (yn->type == YAML_SCALAR_NODE) {
        gs_ynode *n = node_new(GS_YNODE_SCALAR, c->origin, line);
        if (!n) goto oom;
        n->text = dup_str((const char *)yn->data.scalar.value, yn->data.scalar.length);
        if (!n->text) {
            gs_ytree_free(n);
            goto oom;
        }
        if (strlen(n->text) != yn->data.scalar.length) {
            gs_ytree_free(n);
            gs_error_set(c->err, GS_ERR_INPUT, c->origin, line, NULL, "NUL character in a value");
            return NULL;
        }
        n->quoted = yn->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
        return n;
    }
    if (yn->type == YAML_SEQUENCE_NODE) {
        gs_ynode *n = node_new(GS_YNODE_SEQ, c->origin, line);
        if (!n) goto oom;
        for (yaml_node_item_t *it = yn->data.sequence.items.start; it < yn->data.sequence.items.top; it++) {
            gs_ynode *child = convert(c, yaml_document_get_node(c->doc, *it), depth + 1, path);
            if (!child) {
                gs_ytree_free(n);
                return NULL;
            }
            if (node_append(n, NULL, 0, child)) {
                gs_ytree_free(child);
                gs_ytree_free(n);
                goto oom;
            }
        }
        return n;
    }
    if (yn->type == YAML_MAPPING_NODE) {
        gs_ynode *n = node_new(GS_YNODE_MAP, c->origin, line);
        if (!n) goto oom;
        for (yaml_node_pair_t *p = yn->data.mapping.pairs.start; p < yn->data.mapping.pairs.top; p++) {
            yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
            int kline = mark_line(c, k->start_mark);
            if (k->type != YAML_SCALAR_NODE) {
                gs_ytree_free(n);
                gs_error_set(c->err, GS_ERR_INPUT, c->origin, kline, NULL, "a key must be a plain name");
                return NULL;
            }
            const char *key = (const char *)k->data.scalar.value;
            char sub[256];
            snprintf(sub, sizeof sub, "%s%s%s", path, path[0] ? "." : "", key);
            if (gs_ytree_get(n, key)) {
                gs_ytree_free(n);
                gs_error_set(c->err, GS_ERR_INPUT, c->origin, kline, sub, "duplicate key");
                return NULL;
            }
            gs_ynode *child = convert(c, yaml_document_get_node(c->doc, p->value), depth + 1, sub);
            if (!child) {
                gs_ytree_free(n);
                return NULL;
            }
            if (node_append(n, key, kline, child)) {
                gs_ytree_free(child);
                gs_ytree_free(n);
                goto oom;
            }
        }
        return n;
    }
    gs_error_set(c->err, GS_ERR_INPUT, c->origin, line, NULL, "empty YAML node");
    return NULL;
oom:
    gs_error_set(c->err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
    return NULL;
}

/* libyaml's error as a message. A reader error (bad UTF-8, a control
 * character) has a byte offset and no mark, so its line is counted from the
 * text; a memory error is an allocation failure, not the user's syntax. */
static void parser_error(const yaml_parser_t *parser, const char *text, size_t len, const char *origin, int from_set,
                         gs_error *err)
{
    if (parser->error == YAML_MEMORY_ERROR) {
        gs_error_set(err, GS_ERR_INTERNAL, origin, 0, NULL, "out of memory while parsing the YAML");
        return;
    }
    int line = (int)parser->problem_mark.line + 1;
    if (parser->error == YAML_READER_ERROR) {
        line = gs_yaml_line_of(text, len, parser->problem_offset);
        if (parser->problem_value != -1)
            gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL, "%s (byte 0x%02x)",
                         parser->problem ? parser->problem : "cannot read the text", (unsigned)parser->problem_value);
        else
            gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL, "%s",
                         parser->problem ? parser->problem : "cannot read the text");
        return;
    }
    gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL, "YAML syntax error: %s%s%s",
                 parser->problem ? parser->problem : "unknown problem", parser->context ? " " : "",
                 parser->context ? parser->context : "");
}

static gs_ynode *load(yaml_parser_t *parser, const char *text, size_t len, const char *origin, int from_set,
                      gs_error *err)
{
    yaml_document_t doc;
    if (!yaml_parser_load(parser, &doc)) {
        parser_error(parser, text, len, origin, from_set, err);
        return NULL;
    }
    gs_ynode *root = NULL;
    yaml_node_t *top = yaml_document_get_root_node(&doc);
    if (!top) {
        root = node_new(GS_YNODE_SCALAR, origin, 0);
        if (root) root->text = dup_str("", 0);
        if (!root || !root->text) {
            gs_ytree_free(root);
            root = NULL;
            gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
        }
    } else {
        convert_ctx c = {&doc, origin, from_set, 0, err};
        root = convert(&c, top, 0, "");
    }
    yaml_document_delete(&doc);
    if (root && top) {
        /* A second document would be silently ignored otherwise. */
        yaml_document_t next;
        if (yaml_parser_load(parser, &next)) {
            int more = yaml_document_get_root_node(&next) != NULL;
            yaml_document_delete(&next);
            if (more) {
                gs_ytree_free(root);
                gs_error_set(err, GS_ERR_INPUT, origin, 0, NULL, "more than one YAML document");
                return NULL;
            }
        }
    }
    return root;
}

/* The bounds check, then libyaml on the text. */
static gs_ynode *parse_text(const char *text, size_t len, const char *origin, int from_set, gs_error *err)
{
    if (gs_yaml_bounds_check(text, len, origin, from_set, err)) return NULL;
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) {
        gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
        return NULL;
    }
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    gs_ynode *root = load(&parser, text, len, origin, from_set, err);
    yaml_parser_delete(&parser);
    return root;
}

gs_ynode *gs_ytree_load_file(const char *path, gs_error *err)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot read: it is a folder, not a YAML file");
        return NULL;
    }
    FILE *f = fopen(path, "rb");
    if (!f) {
        gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot read: %s", strerror(errno));
        return NULL;
    }
    /* At most GS_YAML_MAX_BYTES + 1 bytes are read, so an endless file
     * (a device, a pipe) ends too. */
    char *text = malloc((size_t)GS_YAML_MAX_BYTES + 1);
    if (!text) {
        fclose(f);
        gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL, "out of memory reading the file");
        return NULL;
    }
    size_t len = fread(text, 1, (size_t)GS_YAML_MAX_BYTES + 1, f);
    int read_failed = ferror(f);
    int read_errno = errno;
    fclose(f);
    gs_ynode *root = NULL;
    if (read_failed)
        gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "read error: %s", strerror(read_errno));
    else if (len > (size_t)GS_YAML_MAX_BYTES)
        gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "larger than %ld KiB; a scene or vehicle file is a few KiB",
                     GS_YAML_MAX_BYTES / 1024);
    else
        root = parse_text(text, len, path, 0, err);
    free(text);
    return root;
}

gs_ynode *gs_ytree_parse(const char *text, const char *origin, gs_error *err)
{
    size_t len = strlen(text);
    if (len > (size_t)GS_YAML_MAX_BYTES) {
        gs_error_set(err, GS_ERR_INPUT, origin, 0, NULL, "value longer than %ld KiB", GS_YAML_MAX_BYTES / 1024);
        return NULL;
    }
    return parse_text(text, len, origin, !strcmp(origin, "--set"), err);
}

gs_ynode *gs_ytree_get(const gs_ynode *map, const char *key)
{
    if (!map || map->kind != GS_YNODE_MAP) return NULL;
    for (int i = 0; i < map->n; i++)
        if (!strcmp(map->keys[i], key)) return map->items[i];
    return NULL;
}

/* Walks path; returns the parent map of the last component and its index. */
static const gs_ynode *walk(const gs_ynode *root, const char *path, int *index)
{
    const gs_ynode *cur = root;
    const char *p = path;
    for (;;) {
        const char *dot = strchr(p, '.');
        size_t len = dot ? (size_t)(dot - p) : strlen(p);
        if (!cur || cur->kind != GS_YNODE_MAP) return NULL;
        int found = -1;
        for (int i = 0; i < cur->n; i++)
            if (strlen(cur->keys[i]) == len && !strncmp(cur->keys[i], p, len)) found = i;
        if (found < 0) return NULL;
        if (!dot) {
            *index = found;
            return cur;
        }
        cur = cur->items[found];
        p = dot + 1;
    }
}

gs_ynode *gs_ytree_find(const gs_ynode *root, const char *path)
{
    int i;
    const gs_ynode *parent = walk(root, path, &i);
    return parent ? parent->items[i] : NULL;
}

int gs_ytree_key_line(const gs_ynode *root, const char *path)
{
    int i;
    const gs_ynode *parent = walk(root, path, &i);
    return parent ? parent->key_lines[i] : 0;
}

int gs_ytree_set(gs_ynode *root, const char *path, gs_ynode *value, gs_error *err)
{
    gs_ynode *cur = root;
    const char *p = path;
    if (!path[0] || path[0] == '.' || path[strlen(path) - 1] == '.' || strstr(path, "..")) {
        gs_ytree_free(value);
        return gs_error_set(err, GS_ERR_INPUT, "--set", 0, path, "not a key path (expected e.g. sea.hs_m)");
    }
    for (;;) {
        const char *dot = strchr(p, '.');
        size_t len = dot ? (size_t)(dot - p) : strlen(p);
        if (cur->kind != GS_YNODE_MAP) {
            gs_ytree_free(value);
            return gs_error_set(err, GS_ERR_INPUT, "--set", 0, path, "'%.*s' is inside a value that is not a section",
                                (int)len, p);
        }
        char key[128];
        if (len >= sizeof key) {
            gs_ytree_free(value);
            return gs_error_set(err, GS_ERR_INPUT, "--set", 0, path, "key too long");
        }
        memcpy(key, p, len);
        key[len] = '\0';
        int found = -1;
        for (int i = 0; i < cur->n; i++)
            if (!strcmp(cur->keys[i], key)) found = i;
        if (!dot) {
            if (found >= 0) {
                gs_ytree_free(cur->items[found]);
                cur->items[found] = value;
                cur->key_lines[found] = 0;
                return 0;
            }
            if (node_append(cur, key, 0, value)) goto oom;
            return 0;
        }
        if (found < 0) {
            gs_ynode *map = node_new(GS_YNODE_MAP, "--set", 0);
            if (!map) goto oom;
            if (node_append(cur, key, 0, map)) {
                gs_ytree_free(map);
                goto oom;
            }
            found = cur->n - 1;
        }
        cur = cur->items[found];
        p = dot + 1;
    }
oom:
    gs_ytree_free(value);
    return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
}

int gs_ynode_is_null(const gs_ynode *node)
{
    if (!node || node->kind != GS_YNODE_SCALAR || node->quoted) return 0;
    const char *t = node->text;
    return !t[0] || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") || !strcmp(t, "NULL");
}
