/* compose: integer source-over, so results are exact and repeatable. */
#include <string.h>

#include "compose.h"

static inline uint8_t over(uint8_t s, uint8_t d, uint8_t a)
{
    /* s + d (255 - a) / 255, rounded */
    unsigned v = (unsigned)d * (255u - a) + 127u;
    v = s + (v + (v >> 8)) / 256u;
    return (uint8_t)(v > 255u ? 255u : v);
}

static int clip(int *x, int *y, int *w, int *h, int *sx, int *sy, int width, int height)
{
    *sx = *x < 0 ? -*x : 0;
    *sy = *y < 0 ? -*y : 0;
    int x0 = *x + *sx, y0 = *y + *sy;
    int x1 = *x + *w > width ? width : *x + *w, y1 = *y + *h > height ? height : *y + *h;
    if (x1 <= x0 || y1 <= y0) return 0;
    *x = x0, *y = y0, *w = x1 - x0, *h = y1 - y0;
    return 1;
}

void gs_compose_argb32(uint8_t *rgba, int width, int height, const uint8_t *src, int stride, int w, int h, int x, int y)
{
    int sx, sy;
    if (!clip(&x, &y, &w, &h, &sx, &sy, width, height)) return;
    for (int j = 0; j < h; j++) {
        const uint8_t *srow = src + (size_t)(sy + j) * (size_t)stride + (size_t)sx * 4;
        uint8_t *d = rgba + ((size_t)(y + j) * (size_t)width + (size_t)x) * 4;
        for (int i = 0; i < w; i++, d += 4, srow += 4) {
            uint32_t p;
            memcpy(&p, srow, 4);
            uint8_t a = (uint8_t)(p >> 24);
            if (a == 0) continue;
            d[0] = over((uint8_t)(p >> 16), d[0], a);
            d[1] = over((uint8_t)(p >> 8), d[1], a);
            d[2] = over((uint8_t)p, d[2], a);
            d[3] = 255;
        }
    }
}

void gs_compose_rgba_premul(uint8_t *rgba, int width, int height, const uint8_t *src, int w, int h, int x, int y)
{
    int sx, sy, src_w = w;
    if (!clip(&x, &y, &w, &h, &sx, &sy, width, height)) return;
    for (int j = 0; j < h; j++) {
        const uint8_t *s = src + ((size_t)(sy + j) * (size_t)src_w + (size_t)sx) * 4;
        uint8_t *d = rgba + ((size_t)(y + j) * (size_t)width + (size_t)x) * 4;
        for (int i = 0; i < w; i++, d += 4, s += 4) {
            if (s[3] == 0) continue;
            for (int c = 0; c < 3; c++) d[c] = over(s[c], d[c], s[3]);
            d[3] = 255;
        }
    }
}
