/* compose: putting overlays into a finished frame (RGBA, top row first):
 * the HUD panels, and the hook for figure insets (issue 4) which hand in
 * their own premultiplied images. */
#ifndef GS_COMPOSE_H
#define GS_COMPOSE_H

#include <stdint.h>

/* Source-over of a premultiplied image whose pixels are cairo ARGB32 words
 * (native-endian 0xAARRGGBB) at (x, y); clipped to the frame. */
void gs_compose_argb32(uint8_t *rgba, int width, int height, const uint8_t *src, int src_stride, int src_w, int src_h,
                       int x, int y);
/* Source-over of a premultiplied RGBA image (bytes R, G, B, A) at (x, y). */
void gs_compose_rgba_premul(uint8_t *rgba, int width, int height, const uint8_t *src, int src_w, int src_h, int x,
                            int y);

#endif
