/* title_card: the card over the first second of a report video (title and
 * a line under it, by default the scene name and the sea state), drawn
 * once with pango/cairo and composited into each of those frames with the
 * integer source-over of compose.c (deterministic bytes). */
#ifndef GS_TITLE_CARD_H
#define GS_TITLE_CARD_H

#include <stdint.h>

typedef struct gs_title_card gs_title_card;

/* NULL when out of memory. subtitle may be NULL or "". */
gs_title_card *gs_title_card_make(int width, int height, const char *title, const char *subtitle);
void gs_title_card_free(gs_title_card *c);
/* Composites the card into the frame (width x height of make, top row first). */
void gs_title_card_draw(const gs_title_card *c, uint8_t *rgba);

#endif
