/* ytree: a YAML document as a small tree of maps, sequences and scalars that
 * remembers where every node came from (file and line, or "--set"). libyaml
 * does the parsing; the tree exists so that --set overrides can be grafted in
 * before validation and errors can still point at the right line. */
#ifndef GS_YTREE_H
#define GS_YTREE_H

#include "../sim/error.h"

typedef enum gs_ynode_kind { GS_YNODE_SCALAR = 0, GS_YNODE_SEQ, GS_YNODE_MAP } gs_ynode_kind;

typedef struct gs_ynode gs_ynode;
struct gs_ynode {
    gs_ynode_kind kind;
    char *origin;   /* file path, or "--set" */
    int line;       /* 1-based; 0 for --set values */
    char *text;     /* scalar text ("" for an empty value) */
    int quoted;     /* scalar was quoted: a string, never a number */
    int n, cap;     /* children */
    char **keys;    /* map keys (NULL for sequences) */
    int *key_lines; /* line of each key */
    gs_ynode **items;
};

/* Parses a whole file / a string (one document). An empty document gives an
 * empty scalar. Errors name the origin and line. */
gs_ynode *gs_ytree_load_file(const char *path, gs_error *err);
gs_ynode *gs_ytree_parse(const char *text, const char *origin, gs_error *err);
void gs_ytree_free(gs_ynode *node);

/* Child of a map by key, NULL if absent or not a map. */
gs_ynode *gs_ytree_get(const gs_ynode *map, const char *key);
/* Node at a dotted path ("sea.hs_m") below root; NULL if absent. */
gs_ynode *gs_ytree_find(const gs_ynode *root, const char *path);
/* Line of the key that names the node at path (0 if absent). */
int gs_ytree_key_line(const gs_ynode *root, const char *path);

/* Puts value at the dotted path, replacing what is there and creating maps
 * on the way. Takes ownership of value. Fails (err, key = path) when the path
 * runs through a scalar or a sequence. */
int gs_ytree_set(gs_ynode *root, const char *path, gs_ynode *value, gs_error *err);

/* Is this scalar YAML's null (empty, "~", "null") and unquoted? */
int gs_ynode_is_null(const gs_ynode *node);

#endif
