/* scene_origin: where a scene's render.* and sim.* keys were given (the
 * scene file and line, or "--set"), kept after loading so that an error a
 * command finds later - an output name that is not allowed, a render of too
 * many frames, a codec the FFmpeg lacks - still names file, line and key
 * like an error of the loader. */
#ifndef GS_SCENE_ORIGIN_H
#define GS_SCENE_ORIGIN_H

#include "../sim/error.h"
#include "ytree.h"

#define GS_SCENE_ORIGINS_MAX 64

typedef struct gs_key_origin {
    char key[48];   /* "render.video_file" */
    char file[512]; /* the scene file, or "--set" */
    int line;       /* 0 for --set */
} gs_key_origin;

typedef struct gs_scene_origins {
    int n;
    gs_key_origin at[GS_SCENE_ORIGINS_MAX];
} gs_scene_origins;

/* Records the keys of root's render: and sim: sections. */
void gs_scene_origins_record(gs_scene_origins *o, const gs_ynode *root);
/* The origin of key, or NULL if the scene did not give it. */
const gs_key_origin *gs_scene_origin(const gs_scene_origins *o, const char *key);
/* An input error (GS_ERR_INPUT) at key's origin; at scene_path, line 0,
 * when the scene did not give the key (a default). Returns -1. */
int gs_scene_origin_error(gs_error *err, const gs_scene_origins *o, const char *scene_path, const char *key,
                          const char *fmt, ...) GS_PRINTF(5, 6);

#endif
