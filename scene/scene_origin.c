/* scene_origin: see scene_origin.h. */
#include "scene_origin.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void gs_scene_origins_record(gs_scene_origins *o, const gs_ynode *root)
{
    static const char *const SECTIONS[] = {"render", "sim"};
    o->n = 0;
    for (int s = 0; s < 2; s++) {
        const gs_ynode *sec = gs_ytree_get(root, SECTIONS[s]);
        if (!sec || sec->kind != GS_YNODE_MAP) continue;
        for (int i = 0; i < sec->n && o->n < GS_SCENE_ORIGINS_MAX; i++) {
            gs_key_origin *k = &o->at[o->n++];
            snprintf(k->key, sizeof k->key, "%s.%s", SECTIONS[s], sec->keys[i]);
            snprintf(k->file, sizeof k->file, "%s", sec->items[i]->origin ? sec->items[i]->origin : "");
            k->line = sec->items[i]->line;
        }
    }
}

const gs_key_origin *gs_scene_origin(const gs_scene_origins *o, const char *key)
{
    for (int i = 0; i < o->n; i++)
        if (!strcmp(o->at[i].key, key)) return &o->at[i];
    return NULL;
}

int gs_scene_origin_error(gs_error *err, const gs_scene_origins *o, const char *scene_path, const char *key,
                          const char *fmt, ...)
{
    char msg[480];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const gs_key_origin *k = gs_scene_origin(o, key);
    return gs_error_set(err, GS_ERR_INPUT, k ? k->file : scene_path, k ? k->line : 0, key, "%s", msg);
}
