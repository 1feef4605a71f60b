/* test_imgcheck_hash: PNG decoding and the two image hashes. The exact hash
 * must follow the pixels, not the file bytes; the pHash must shrug off a
 * brightness change and tell unrelated pictures apart. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <png.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <xxhash.h>

#include "hash.h"
#include "test_imgcheck_synth.h"

static const char *tmp_path(const char *name) { return synth_tmp_path("hash", name); }

static long read_file(const char *path, unsigned char *buf, long cap)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    long n = (long)fread(buf, 1, (size_t)cap, f);
    fclose(f);
    return n;
}

/* Same pixels, four encodings (zlib level, filter, RGB vs RGBA, Adam7):
 * four different files, one decoded image, one exact hash. */
static void exact_hash_ignores_png_encoding(void **state)
{
    (void)state;
    gs_image base, back;
    assert_true(synth_make(&base, &(synth_desc){0}));
    gs_exact_hash want = gs_image_exact_hash(&base);
    const gs_png_write_desc enc[4] = {
        {.zlib_level = 1, .filters = PNG_FILTER_NONE},
        {.zlib_level = 9, .filters = PNG_FILTER_PAETH},
        {.drop_alpha = true},
        {.interlace = true, .filters = PNG_FILTER_SUB},
    };
    static unsigned char bytes[4][200000];
    long size[4];
    for (int i = 0; i < 4; i++) {
        char name[32];
        snprintf(name, sizeof name, "enc%d.png", i);
        const char *path = tmp_path(name);
        assert_int_equal(gs_image_save_png(&base, path, &enc[i], NULL), 0);
        size[i] = read_file(path, bytes[i], sizeof bytes[i]);
        assert_true(size[i] > 0 && size[i] < (long)sizeof bytes[i]);
        assert_int_equal(gs_image_load_png(&back, path, NULL), 0);
        assert_int_equal(back.width, 320);
        assert_int_equal(back.height, 180);
        assert_memory_equal(back.rgba, base.rgba, 320 * 180 * 4);
        assert_true(gs_exact_hash_equal(gs_image_exact_hash(&back), want));
        gs_image_free(&back);
    }
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            assert_true(size[i] != size[j] || memcmp(bytes[i], bytes[j], (size_t)size[i]) != 0);
    gs_image_free(&base);
}

static void exact_hash_sees_one_pixel(void **state)
{
    (void)state;
    gs_image img;
    assert_true(synth_make(&img, &(synth_desc){0}));
    gs_exact_hash h0 = gs_image_exact_hash(&img);
    uint8_t *p = gs_image_pixel(&img, 200, 100);
    p[1] ^= 1; /* one green level, one pixel */
    assert_false(gs_exact_hash_equal(gs_image_exact_hash(&img), h0));
    p[1] ^= 1;
    assert_true(gs_exact_hash_equal(gs_image_exact_hash(&img), h0));
    gs_image_free(&img);
}

/* The documented byte stream (hash.h), hashed in one call, must give the
 * library's streamed result; and the size is part of the stream. */
static void exact_hash_follows_its_definition(void **state)
{
    (void)state;
    gs_image a, b;
    assert_int_equal(gs_image_make(&a, 4, 2, NULL), 0);
    assert_int_equal(gs_image_make(&b, 2, 4, NULL), 0);
    for (int i = 0; i < 32; i++) a.rgba[i] = b.rgba[i] = (uint8_t)(i * 7 + 3);
    unsigned char stream[8 + 32] = {4, 0, 0, 0, 2, 0, 0, 0};
    memcpy(stream + 8, a.rgba, 32);
    XXH128_canonical_t c;
    XXH128_canonicalFromHash(&c, XXH3_128bits(stream, sizeof stream));
    gs_exact_hash ha = gs_image_exact_hash(&a);
    assert_memory_equal(ha.bytes, c.digest, 16);
    assert_false(gs_exact_hash_equal(ha, gs_image_exact_hash(&b)));
    gs_image_free(&a);
    gs_image_free(&b);
}

static void hash_hex_round_trips(void **state)
{
    (void)state;
    gs_image img;
    assert_true(synth_make(&img, &(synth_desc){0}));
    gs_exact_hash h = gs_image_exact_hash(&img), back;
    char hex[33], pre[48];
    gs_exact_hash_hex(h, hex);
    assert_int_equal(strlen(hex), 32);
    assert_int_equal(gs_exact_hash_parse(hex, &back), 0);
    assert_true(gs_exact_hash_equal(h, back));
    snprintf(pre, sizeof pre, "xxh3-128:%s", hex);
    assert_int_equal(gs_exact_hash_parse(pre, &back), 0);
    assert_true(gs_exact_hash_equal(h, back));
    assert_int_equal(gs_exact_hash_parse("1234", &back), -1);
    hex[5] = 'g';
    assert_int_equal(gs_exact_hash_parse(hex, &back), -1);
    uint64_t p = gs_image_phash(&img), q;
    char phex[17];
    gs_phash_hex(p, phex);
    assert_int_equal(gs_phash_parse(phex, &q), 0);
    assert_true(p == q);
    assert_int_equal(gs_phash_distance(0, ~0ULL), 64);
    assert_int_equal(gs_phash_distance(0x8000000000000001ULL, 1), 1);
    gs_image_free(&img);
}

/* Adding c to R, G and B adds c to the luma (the BT.601 weights sum to 1)
 * and so, by linearity of the DCT, changes only the DC term: the AC bits
 * cannot move unless a channel clips. The synth picture's largest sample is
 * 240, so +10 does not clip; at most the DC bit may flip. */
static void phash_ignores_brightening(void **state)
{
    (void)state;
    gs_image a, b;
    assert_true(synth_make(&a, &(synth_desc){0}));
    assert_true(synth_make(&b, &(synth_desc){.brighten = 10}));
    assert_false(gs_exact_hash_equal(gs_image_exact_hash(&a), gs_image_exact_hash(&b)));
    uint64_t ac = ~(1ULL << 63);
    assert_true((gs_image_phash(&a) & ac) == (gs_image_phash(&b) & ac));
    gs_image_free(&a);
    gs_image_free(&b);
}

/* Unrelated pictures should disagree in about half of the bits. */
static void phash_separates_unrelated(void **state)
{
    (void)state;
    gs_image a, b;
    assert_true(synth_make(&a, &(synth_desc){0}));
    assert_true(synth_unrelated(&b, 320, 180));
    int d = gs_phash_distance(gs_image_phash(&a), gs_image_phash(&b));
    assert_true(d >= 20);
    gs_image_free(&a);
    gs_image_free(&b);
}

/* Transposing the picture transposes its DCT, and the median of the AC
 * terms stays the same: the hash bits must transpose too. */
static uint64_t transpose_bits(uint64_t h)
{
    uint64_t t = h & (1ULL << 63);
    for (int v = 0; v < 8; v++)
        for (int u = 0; u < 8; u++)
            if (h & (1ULL << (63 - (8 * v + u)))) t |= 1ULL << (63 - (8 * u + v));
    return t;
}

static void phash_transposes_with_the_image(void **state)
{
    (void)state;
    gs_image a, t;
    assert_true(synth_make(&a, &(synth_desc){0}));
    assert_int_equal(gs_image_make(&t, a.height, a.width, NULL), 0);
    for (int y = 0; y < a.height; y++)
        for (int x = 0; x < a.width; x++) memcpy(gs_image_pixel(&t, y, x), gs_image_pixel(&a, x, y), 4);
    uint64_t ha = gs_image_phash(&a), ht = gs_image_phash(&t);
    assert_true(ha != ht); /* the picture is not symmetric, so this says something */
    assert_true(ht == transpose_bits(ha));
    gs_image_free(&a);
    gs_image_free(&t);
}

/* Area averaging: a 64x36 picture blown up 5x by pixel replication covers
 * each 32x32 cell with exactly the same source values, so the pHash must
 * not change. */
static void phash_survives_integer_upscaling(void **state)
{
    (void)state;
    gs_image small, big;
    assert_true(synth_make(&small, &(synth_desc){.width = 64, .height = 36}));
    assert_int_equal(gs_image_make(&big, 320, 180, NULL), 0);
    for (int y = 0; y < 180; y++)
        for (int x = 0; x < 320; x++) memcpy(gs_image_pixel(&big, x, y), gs_image_pixel(&small, x / 5, y / 5), 4);
    assert_true(gs_image_phash(&small) == gs_image_phash(&big));
    gs_image_free(&small);
    gs_image_free(&big);
}

static void phash_tells_black_from_white(void **state)
{
    (void)state;
    gs_image k, w;
    assert_int_equal(gs_image_make(&k, 64, 64, NULL), 0);
    assert_int_equal(gs_image_make(&w, 64, 64, NULL), 0);
    memset(w.rgba, 255, 64 * 64 * 4);
    for (int i = 0; i < 64 * 64; i++) k.rgba[i * 4 + 3] = 255;
    assert_true(gs_image_phash(&k) == 0); /* all AC terms are exactly 0, DC dark */
    assert_true(gs_image_phash(&w) & (1ULL << 63));
    gs_image_free(&k);
    gs_image_free(&w);
}

/* Writes a PNG the library's writer cannot: 16-bit RGB, or 8-bit palette. */
static void write_raw_png(const char *path, int w, int h, int depth, int color, png_bytep *rows, png_colorp palette,
                          int npal)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    assert_non_null(info);
    if (setjmp(png_jmpbuf(png))) fail_msg("libpng failed writing %s", path);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    if (palette) png_set_PLTE(png, info, palette, npal);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

/* 16-bit samples v*257 are exactly v in 8 bits; palette indices expand to
 * their colours with alpha 255. Both decode to the same RGBA as 8-bit. */
static void other_png_formats_decode_to_rgba8(void **state)
{
    (void)state;
    enum { W = 8, H = 3 };
    static png_byte rgb16[H][W * 6], pal8[H][W];
    png_bytep rows16[H], rows8[H];
    png_color palette[4] = {{0, 0, 0}, {10, 20, 30}, {200, 100, 50}, {255, 255, 255}};
    for (int y = 0; y < H; y++) {
        rows16[y] = rgb16[y];
        rows8[y] = pal8[y];
        for (int x = 0; x < W; x++) {
            for (int c = 0; c < 3; c++) {
                unsigned v = (unsigned)((x * 30 + y * 7 + c * 50) % 256) * 257u;
                rgb16[y][x * 6 + c * 2] = (png_byte)(v >> 8);
                rgb16[y][x * 6 + c * 2 + 1] = (png_byte)(v & 255);
            }
            pal8[y][x] = (png_byte)((x + y) % 4);
        }
    }
    const char *p16 = tmp_path("rgb16.png"), *ppal = tmp_path("palette.png");
    write_raw_png(p16, W, H, 16, PNG_COLOR_TYPE_RGB, rows16, NULL, 0);
    write_raw_png(ppal, W, H, 8, PNG_COLOR_TYPE_PALETTE, rows8, palette, 4);
    gs_image a, b;
    assert_int_equal(gs_image_load_png(&a, p16, NULL), 0);
    assert_int_equal(gs_image_load_png(&b, ppal, NULL), 0);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = gs_image_pixel(&a, x, y), *q = gs_image_pixel(&b, x, y);
            for (int c = 0; c < 3; c++) assert_int_equal(p[c], (x * 30 + y * 7 + c * 50) % 256);
            assert_int_equal(p[3], 255);
            const png_color *e = &palette[(x + y) % 4];
            assert_int_equal(q[0], e->red);
            assert_int_equal(q[1], e->green);
            assert_int_equal(q[2], e->blue);
            assert_int_equal(q[3], 255);
        }
    gs_image_free(&a);
    gs_image_free(&b);
}

static void bad_files_are_input_errors(void **state)
{
    (void)state;
    gs_image img;
    gs_error err = {0};
    const char *missing = tmp_path("does-not-exist.png");
    remove(missing);
    assert_int_equal(gs_image_load_png(&img, missing, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.file, missing);
    assert_null(img.rgba);

    const char *text = tmp_path("text.png");
    FILE *f = fopen(text, "w");
    assert_non_null(f);
    fputs("this is not a picture\n", f);
    fclose(f);
    assert_int_equal(gs_image_load_png(&img, text, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_non_null(strstr(err.message, "not a PNG"));

    /* a real PNG cut short after 300 bytes */
    gs_image full;
    assert_true(synth_make(&full, &(synth_desc){0}));
    const char *whole = tmp_path("whole.png"), *cut = tmp_path("truncated.png");
    assert_int_equal(gs_image_save_png(&full, whole, NULL, NULL), 0);
    static unsigned char bytes[300];
    long n = read_file(whole, bytes, sizeof bytes);
    assert_int_equal(n, 300);
    f = fopen(cut, "wb");
    assert_non_null(f);
    fwrite(bytes, 1, 300, f);
    fclose(f);
    assert_int_equal(gs_image_load_png(&img, cut, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.file, cut);
    assert_null(img.rgba);
    gs_image_free(&full);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_hash_ignores_png_encoding),   cmocka_unit_test(exact_hash_sees_one_pixel),
        cmocka_unit_test(exact_hash_follows_its_definition), cmocka_unit_test(hash_hex_round_trips),
        cmocka_unit_test(phash_ignores_brightening),         cmocka_unit_test(phash_separates_unrelated),
        cmocka_unit_test(phash_transposes_with_the_image),   cmocka_unit_test(phash_survives_integer_upscaling),
        cmocka_unit_test(phash_tells_black_from_white),      cmocka_unit_test(other_png_formats_decode_to_rgba8),
        cmocka_unit_test(bad_files_are_input_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
