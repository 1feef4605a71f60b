/* test_render_post: the frame's final pass (render/post_aa.c) on synthetic
 * images. The copy mode returns the image exactly (and top row first); the
 * FXAA-style pass gives a hard two-level diagonal edge intermediate values
 * along it, leaves every pixel away from the edge bit for bit as it was, and
 * leaves a smooth gradient (a sky) untouched. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../render/gl_context.h"
#include "../render/post_aa.h"

enum { W = 96, H = 64 };

static gs_gl_context *ctx;

static int setup(void **state)
{
    (void)state;
    gs_gl_context_desc cd = {.backend = GS_GL_BACKEND_OSMESA};
    gs_error err;
    memset(&err, 0, sizeof err);
    ctx = gs_gl_context_make(&cd, &err);
    if (!ctx) fprintf(stderr, "context: %s\n", err.message);
    return ctx ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    gs_gl_context_free(ctx);
    return 0;
}

/* Signed distance (in pixels, roughly) of pixel centre (x, y) from the line
 * y = 0.4 x + 12: a slope FXAA has to search along. */
static double edge_dist(int x, int y) { return ((double)y + 0.5) - (0.4 * ((double)x + 0.5) + 12.0); }

static uint8_t *diagonal_image(void)
{
    uint8_t *px = malloc((size_t)W * H * 4);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = px + ((size_t)y * W + x) * 4;
            uint8_t v = edge_dist(x, y) > 0 ? 230 : 20;
            p[0] = v, p[1] = v, p[2] = v, p[3] = 255;
        }
    return px;
}

static uint8_t *apply(gs_aa_mode mode, const uint8_t *in)
{
    gs_post p;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_post_make(&p, W, H, mode, 0, &err), 0);
    uint8_t *out = malloc((size_t)W * H * 4);
    assert_int_equal(gs_post_apply(&p, in, out, &err), 0);
    gs_post_free(&p);
    return out;
}

static void test_copy_is_exact(void **state)
{
    (void)state;
    uint8_t *in = diagonal_image();
    in[0] = 7; /* top-left marker: a flip would move it */
    uint8_t *out = apply(GS_AA_NONE, in);
    assert_memory_equal(in, out, (size_t)W * H * 4);
    free(in);
    free(out);
}

static void test_diagonal_edge_gets_intermediate_values(void **state)
{
    (void)state;
    uint8_t *in = diagonal_image();
    long before = 0, after = 0, edge_pixels = 0, changed_far = 0;
    uint8_t *out = apply(GS_AA_FXAA, in);
    for (int y = 1; y < H - 1; y++)
        for (int x = 1; x < W - 1; x++) {
            size_t i = ((size_t)y * W + x) * 4;
            int a = in[i], b = out[i];
            before += a != 20 && a != 230;
            double d = edge_dist(x, y);
            if (d > -1.0 && d < 1.0) {
                edge_pixels++;
                after += b > 25 && b < 225;
            }
            if (d < -2.5 || d > 2.5) changed_far += memcmp(in + i, out + i, 4) != 0;
            /* the result never leaves the range of the two sides */
            assert_true(b >= 20 && b <= 230);
        }
    assert_int_equal(before, 0);
    assert_true(edge_pixels > 100);
    /* the line crosses a row every 2.5 columns: at least one pixel per
     * step of the staircase is blended, about 40 % of those next to the
     * line (observed 75 of 188; the middle of a step stays as it was) */
    assert_true(after * 10 > edge_pixels * 3);
    assert_int_equal(changed_far, 0);
    free(in);
    free(out);
}

static void test_smooth_gradient_untouched(void **state)
{
    (void)state;
    uint8_t *in = malloc((size_t)W * H * 4);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = in + ((size_t)y * W + x) * 4;
            p[0] = (uint8_t)(60 + y), p[1] = (uint8_t)(90 + y + x / 8), p[2] = (uint8_t)(150 + x / 2), p[3] = 255;
        }
    uint8_t *out = apply(GS_AA_FXAA, in);
    assert_memory_equal(in, out, (size_t)W * H * 4);
    free(in);
    free(out);
}

static void test_mode_names(void **state)
{
    (void)state;
    gs_aa_mode m;
    assert_int_equal(gs_aa_mode_parse("", &m), 0);
    assert_int_equal(m, GS_AA_FXAA);
    assert_int_equal(gs_aa_mode_parse("msaa", &m), 0);
    assert_string_equal(gs_aa_mode_name(m), "msaa");
    assert_int_equal(gs_aa_mode_parse("smaa", &m), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_copy_is_exact),
        cmocka_unit_test(test_diagonal_edge_gets_intermediate_values),
        cmocka_unit_test(test_smooth_gradient_untouched),
        cmocka_unit_test(test_mode_names),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
