/* hash: exact (XXH3-128 of decoded RGBA) and perceptual (DCT pHash) image
 * hashes; the definitions are in hash.h. The pHash uses the deterministic
 * cosine of sim/detmath so the same pixels give the same bits everywhere. */
#include "hash.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xxhash.h>

#include "detmath.h"

#define PHASH_N 32 /* side of the reduced luma image */
#define PHASH_K 8  /* side of the low-frequency block kept */

gs_exact_hash gs_image_exact_hash(const gs_image *img)
{
    uint8_t header[8];
    uint32_t w = (uint32_t)img->width, h = (uint32_t)img->height;
    for (int i = 0; i < 4; i++) {
        header[i] = (uint8_t)(w >> (8 * i));
        header[4 + i] = (uint8_t)(h >> (8 * i));
    }
    XXH3_state_t *st = XXH3_createState();
    XXH128_hash_t d;
    if (st && XXH3_128bits_reset(st) == XXH_OK) {
        XXH3_128bits_update(st, header, sizeof header);
        XXH3_128bits_update(st, img->rgba, (size_t)img->width * (size_t)img->height * 4);
        d = XXH3_128bits_digest(st);
    } else {
        abort(); /* XXH3_createState only fails when malloc does */
    }
    XXH3_freeState(st);
    XXH128_canonical_t c;
    XXH128_canonicalFromHash(&c, d);
    gs_exact_hash out;
    memcpy(out.bytes, c.digest, sizeof out.bytes);
    return out;
}

static void hex_bytes(const uint8_t *b, int n, char *out)
{
    static const char digits[] = "0123456789abcdef";
    for (int i = 0; i < n; i++) {
        out[2 * i] = digits[b[i] >> 4];
        out[2 * i + 1] = digits[b[i] & 15];
    }
    out[2 * n] = '\0';
}

static int hex_digit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* n bytes from exactly 2n hex digits, after an optional "name:" prefix. */
static int parse_hex_bytes(const char *s, const char *prefix, uint8_t *b, int n)
{
    size_t pl = strlen(prefix);
    if (!strncmp(s, prefix, pl) && s[pl] == ':') s += pl + 1;
    if ((int)strlen(s) != 2 * n) return -1;
    for (int i = 0; i < n; i++) {
        int hi = hex_digit(s[2 * i]), lo = hex_digit(s[2 * i + 1]);
        if (hi < 0 || lo < 0) return -1;
        b[i] = (uint8_t)(hi * 16 + lo);
    }
    return 0;
}

void gs_exact_hash_hex(gs_exact_hash h, char out[33]) { hex_bytes(h.bytes, 16, out); }

int gs_exact_hash_equal(gs_exact_hash a, gs_exact_hash b) { return memcmp(a.bytes, b.bytes, sizeof a.bytes) == 0; }

int gs_exact_hash_parse(const char *s, gs_exact_hash *out)
{
    return parse_hex_bytes(s, GS_EXACT_HASH_NAME, out->bytes, 16);
}

void gs_phash_hex(uint64_t h, char out[17])
{
    uint8_t b[8];
    for (int i = 0; i < 8; i++) b[i] = (uint8_t)(h >> (56 - 8 * i));
    hex_bytes(b, 8, out);
}

int gs_phash_parse(const char *s, uint64_t *out)
{
    uint8_t b[8];
    if (parse_hex_bytes(s, GS_PHASH_NAME, b, 8)) return -1;
    uint64_t h = 0;
    for (int i = 0; i < 8; i++) h = (h << 8) | b[i];
    *out = h;
    return 0;
}

int gs_phash_distance(uint64_t a, uint64_t b)
{
    uint64_t x = a ^ b;
    int n = 0;
    while (x) {
        x &= x - 1;
        n++;
    }
    return n;
}

/* Weights that average a line of n samples into PHASH_N equal cells: cell c
 * covers [c*n/N, (c+1)*n/N) and each sample counts with its overlap. Works
 * for n < N too (a sample then feeds several cells). first[c]..last[c] are
 * the samples touching cell c; w[c*n + p] their weights, summing to 1. */
typedef struct area_weights {
    int first[PHASH_N], last[PHASH_N];
    double *w;
} area_weights;

static int area_weights_make(area_weights *aw, int n)
{
    aw->w = calloc((size_t)n * PHASH_N, sizeof *aw->w);
    if (!aw->w) return -1;
    double cell = (double)n / PHASH_N;
    for (int c = 0; c < PHASH_N; c++) {
        double lo = cell * c, hi = cell * (c + 1);
        int p0 = (int)lo, p1 = (int)hi;
        if (p1 >= n || (double)p1 == hi) p1--;
        aw->first[c] = p0;
        aw->last[c] = p1;
        for (int p = p0; p <= p1; p++) {
            double a = p > lo ? p : lo, b = p + 1 < hi ? p + 1 : hi;
            aw->w[c * n + p] = (b - a) / cell;
        }
    }
    return 0;
}

/* The 32x32 area-averaged luma, 0..255. */
static int reduce_luma(const gs_image *img, double out[PHASH_N][PHASH_N])
{
    int w = img->width, h = img->height;
    area_weights ax, ay;
    double *rows = calloc((size_t)h * PHASH_N, sizeof *rows); /* h x 32 */
    if (!rows || area_weights_make(&ax, w)) {
        free(rows);
        return -1;
    }
    if (area_weights_make(&ay, h)) {
        free(rows);
        free(ax.w);
        return -1;
    }
    for (int y = 0; y < h; y++) {
        for (int c = 0; c < PHASH_N; c++) {
            double s = 0;
            for (int x = ax.first[c]; x <= ax.last[c]; x++) {
                const uint8_t *p = gs_image_pixel(img, x, y);
                double luma = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
                s += ax.w[c * w + x] * luma;
            }
            rows[y * PHASH_N + c] = s;
        }
    }
    for (int r = 0; r < PHASH_N; r++)
        for (int c = 0; c < PHASH_N; c++) {
            double s = 0;
            for (int y = ay.first[r]; y <= ay.last[r]; y++) s += ay.w[r * h + y] * rows[y * PHASH_N + c];
            out[r][c] = s;
        }
    free(rows);
    free(ax.w);
    free(ay.w);
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

uint64_t gs_image_phash(const gs_image *img)
{
    double f[PHASH_N][PHASH_N];
    if (reduce_luma(img, f)) abort(); /* only on out of memory */
    /* DCT-II basis: cos(pi (2x+1) u / 2N); the scale factors do not change
     * any comparison against the median, so they are left out. */
    double basis[PHASH_K][PHASH_N];
    for (int u = 0; u < PHASH_K; u++)
        for (int x = 0; x < PHASH_N; x++)
            basis[u][x] = gs_cos(3.14159265358979323846 * (2 * x + 1) * u / (2.0 * PHASH_N));
    double rowdct[PHASH_N][PHASH_K]; /* horizontal transform of each row */
    for (int y = 0; y < PHASH_N; y++)
        for (int u = 0; u < PHASH_K; u++) {
            double s = 0;
            for (int x = 0; x < PHASH_N; x++) s += f[y][x] * basis[u][x];
            rowdct[y][u] = s;
        }
    double coef[PHASH_K * PHASH_K];
    for (int v = 0; v < PHASH_K; v++)
        for (int u = 0; u < PHASH_K; u++) {
            double s = 0;
            for (int y = 0; y < PHASH_N; y++) s += rowdct[y][u] * basis[v][y];
            coef[v * PHASH_K + u] = s;
        }
    double ac[PHASH_K * PHASH_K - 1];
    memcpy(ac, coef + 1, sizeof ac);
    qsort(ac, PHASH_K * PHASH_K - 1, sizeof ac[0], cmp_double);
    double median = ac[(PHASH_K * PHASH_K - 1) / 2];
    uint64_t hash = coef[0] / (PHASH_N * PHASH_N) > 127.5 ? 1ULL << 63 : 0;
    for (int k = 1; k < PHASH_K * PHASH_K; k++)
        if (coef[k] > median) hash |= 1ULL << (63 - k);
    return hash;
}
