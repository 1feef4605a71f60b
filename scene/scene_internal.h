/* scene_internal: what scene.c shares with scene_json.c (the key table). */
#ifndef GS_SCENE_INTERNAL_H
#define GS_SCENE_INTERNAL_H

#include "keys.h"
#include "scene.h"

/* The scene key table bound to sc. */
gs_keys_desc gs_scene_keys(gs_scene *sc);

#endif
