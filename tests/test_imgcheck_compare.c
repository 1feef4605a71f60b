/* test_imgcheck_compare: the YIQ pixel comparison and its strict defaults.
 * Each mutation a frame regression must catch (a thin line, a vanished
 * cable, a float moved by two pixels) fails; a re-encoded frame passes; and
 * the pHash alone is shown to be blind to the thin line. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "compare.h"
#include "test_imgcheck_synth.h"

static const char *tmp_path(const char *name) { return synth_tmp_path("compare", name); }

/* cmocka 1.1 has no assert_double_equal */
#define assert_near(a, b, eps) assert_true(fabs((double)(a) - (double)(b)) <= (eps))

static gs_compare_result compare(const gs_image *a, const gs_image *b, const gs_compare_desc *d)
{
    gs_compare_result r;
    gs_error err = {0};
    assert_int_equal(gs_image_compare(a, b, d, &r, NULL, &err), 0);
    return r;
}

static void synth_or_fail(gs_image *img, synth_desc d) { assert_true(synth_make(img, &d)); }

/* The same frame written twice with different encoders and read back. */
static void reencoded_frame_passes(void **state)
{
    (void)state;
    gs_image base, a, b;
    synth_or_fail(&base, (synth_desc){0});
    const char *pa = tmp_path("fast.png"), *pb = tmp_path("small.png");
    assert_int_equal(gs_image_save_png(&base, pa, &(gs_png_write_desc){.zlib_level = 1}, NULL), 0);
    assert_int_equal(gs_image_save_png(&base, pb, &(gs_png_write_desc){.zlib_level = 9, .interlace = true}, NULL), 0);
    assert_int_equal(gs_image_load_png(&a, pa, NULL), 0);
    assert_int_equal(gs_image_load_png(&b, pb, NULL), 0);
    gs_compare_result r = compare(&a, &b, NULL);
    assert_true(r.pass);
    assert_true(r.identical);
    assert_int_equal(r.changed_pixels, 0);
    assert_int_equal(r.diff_pixels, 0);
    assert_int_equal(r.phash_distance, 0);
    assert_true(r.max_distance == 0);
    assert_int_equal(r.max_x, -1);
    gs_image_free(&base);
    gs_image_free(&a);
    gs_image_free(&b);
}

/* A 1-px dark line across a 320x180 frame: 320 pixels, every one far from
 * the sea colours under it (the darkest sea pixel is about (0,30,70) against
 * (20,20,20)), so all 320 count; the default allows none. The pHash hardly
 * moves: on its own it would call the frames the same. */
static void thin_line_fails_while_phash_is_blind(void **state)
{
    (void)state;
    gs_image a, b;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){0});
    synth_line(&b, 0, 120, 319, 120, 20, 20, 20);
    gs_compare_result r = compare(&a, &b, NULL);
    assert_false(r.pass);
    assert_int_equal(r.changed_pixels, 320);
    assert_int_equal(r.diff_pixels, 320);
    assert_int_equal(r.bbox_x0, 0);
    assert_int_equal(r.bbox_x1, 319);
    assert_int_equal(r.bbox_y0, 120);
    assert_int_equal(r.bbox_y1, 120);
    assert_int_equal(r.max_y, 120);
    assert_true(r.max_distance > 0.3);
    assert_true(r.phash_distance <= GS_COMPARE_DEFAULT_PHASH_DISTANCE);
    /* pHash as the only criterion: passes, which is the blindness */
    gs_compare_result p = compare(&a, &b, &(gs_compare_desc){.max_diff_ratio = 1});
    assert_true(p.pass);
    gs_image_free(&a);
    gs_image_free(&b);
}

/* The allowances: the larger of pixel count and ratio applies, inclusive. */
static void allowances_are_inclusive(void **state)
{
    (void)state;
    gs_image a, b;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){0});
    synth_line(&b, 0, 120, 319, 120, 20, 20, 20);
    assert_true(compare(&a, &b, &(gs_compare_desc){.max_diff_pixels = 320}).pass);
    assert_false(compare(&a, &b, &(gs_compare_desc){.max_diff_pixels = 319}).pass);
    assert_true(compare(&a, &b, &(gs_compare_desc){.max_diff_ratio = 320.0 / 57600}).pass);
    assert_false(compare(&a, &b, &(gs_compare_desc){.max_diff_ratio = 319.0 / 57600}).pass);
    assert_true(compare(&a, &b, &(gs_compare_desc){.max_diff_pixels = 320, .max_diff_ratio = 1e-6}).pass);
    gs_image_free(&a);
    gs_image_free(&b);
}

/* The umbilical gone: every one of its pixels must be reported. */
static void hidden_cable_fails(void **state)
{
    (void)state;
    gs_image a, b;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){.hide_cable = true});
    long changed = synth_count_changed(&a, &b);
    assert_true(changed > 50); /* the cable runs about 78 rows */
    gs_compare_result r = compare(&a, &b, NULL);
    assert_false(r.pass);
    assert_int_equal(r.changed_pixels, changed);
    assert_int_equal(r.diff_pixels, changed);
    gs_image_free(&a);
    gs_image_free(&b);
}

/* The float moved by one and by two pixels (a few cm at this scale). */
static void moved_float_fails(void **state)
{
    (void)state;
    gs_image a, b;
    synth_or_fail(&a, (synth_desc){0});
    for (int dx = 1; dx <= 2; dx++) {
        synth_or_fail(&b, (synth_desc){.float_dx = dx});
        gs_compare_result r = compare(&a, &b, NULL);
        assert_false(r.pass);
        assert_true(r.diff_pixels > 0);
        /* the changes sit at the float (x 148..171+dx, y 64..71) and its cable */
        assert_true(r.bbox_x0 >= 148 && r.bbox_x1 <= 171 + dx);
        assert_true(r.bbox_y0 >= 64 && r.bbox_y1 < 150);
        assert_true(r.phash_distance <= GS_COMPARE_DEFAULT_PHASH_DISTANCE);
        gs_image_free(&b);
    }
    gs_image_free(&a);
}

/* YIQ distance of a blue change of 3 levels, from the NTSC YIQ matrix and
 * the pixelmatch weights, by hand: dY = 3*0.11448223, dI = -3*0.32180189,
 * dQ = 3*0.31114694. */
static double blue3_distance(void)
{
    double dy = 3 * 0.11448223, di = -3 * 0.32180189, dq = 3 * 0.31114694;
    return sqrt((0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq) / 35215);
}

/* The water 3 levels bluer: the exact hash sees it, compare reports every
 * changed sea pixel, but each change (0.0038) is below one grey level
 * (0.005), so the tolerant default lets it through; "any change" does not. */
static void water_colour_shift_is_reported(void **state)
{
    (void)state;
    gs_image a, b;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){.water_db = 3});
    assert_false(gs_exact_hash_equal(gs_image_exact_hash(&a), gs_image_exact_hash(&b)));
    long changed = synth_count_changed(&a, &b);
    assert_true(changed > 30000); /* most of the 320x110 sea */
    gs_compare_result r = compare(&a, &b, NULL);
    assert_false(r.identical);
    assert_int_equal(r.changed_pixels, changed);
    assert_int_equal(r.max_channel_delta, 3);
    assert_near(r.max_distance, blue3_distance(), 1e-9);
    assert_int_equal(r.diff_pixels, 0);
    assert_true(r.pass);
    gs_compare_result any = compare(&a, &b, &(gs_compare_desc){.threshold = GS_COMPARE_ANY_CHANGE});
    assert_false(any.pass);
    assert_int_equal(any.diff_pixels, changed);
    /* two levels in green and blue together are above the default */
    gs_image c;
    synth_or_fail(&c, (synth_desc){.water_dg = 2, .water_db = 2});
    gs_compare_result r2 = compare(&a, &c, NULL);
    assert_false(r2.pass);
    assert_int_equal(r2.diff_pixels, synth_count_changed(&a, &c));
    gs_image_free(&a);
    gs_image_free(&b);
    gs_image_free(&c);
}

/* The metric itself: symmetric; black-white is 0.5053*255^2 of 35215
 * (Y differs by 255, I and Q by ~0); the largest distance between corners
 * of the RGB cube is 1, which is what the 35215 normaliser means; a fully
 * transparent pixel counts as white. */
static void yiq_distance_matches_closed_forms(void **state)
{
    (void)state;
    const uint8_t black[4] = {0, 0, 0, 255}, white[4] = {255, 255, 255, 255}, clear[4] = {0, 0, 0, 0};
    assert_near(gs_pixel_distance(black, white), sqrt(0.5053 * 255 * 255 / 35215), 2e-4);
    assert_near(gs_pixel_distance(black, white), gs_pixel_distance(white, black), 0);
    assert_near(gs_pixel_distance(clear, white), 0, 1e-12);
    double worst = 0;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            uint8_t p[4] = {(uint8_t)(i & 1 ? 255 : 0), (uint8_t)(i & 2 ? 255 : 0), (uint8_t)(i & 4 ? 255 : 0), 255};
            uint8_t q[4] = {(uint8_t)(j & 1 ? 255 : 0), (uint8_t)(j & 2 ? 255 : 0), (uint8_t)(j & 4 ? 255 : 0), 255};
            double d = gs_pixel_distance(p, q);
            if (d > worst) worst = d;
        }
    assert_true(worst > 0.999 && worst <= 1.0);
    /* one grey level in all channels sits just below the default threshold */
    const uint8_t g1[4] = {1, 1, 1, 255};
    double d1 = gs_pixel_distance(black, g1);
    assert_near(d1, sqrt(0.5053 / 35215), 2e-6);
    assert_true(d1 < GS_COMPARE_DEFAULT_THRESHOLD);
    const uint8_t g2[4] = {2, 2, 2, 255};
    assert_true(gs_pixel_distance(black, g2) > GS_COMPARE_DEFAULT_THRESHOLD);
}

/* The diff picture marks exactly the counted pixels, red-to-yellow, and
 * fades the rest to grey; sub-threshold changes are light blue. */
static void diff_image_marks_the_counted_pixels(void **state)
{
    (void)state;
    gs_image a, b, diff;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){0});
    synth_line(&b, 0, 120, 319, 120, 20, 20, 20);
    gs_compare_result r;
    assert_int_equal(gs_image_compare(&a, &b, NULL, &r, &diff, NULL), 0);
    assert_int_equal(diff.width, 320);
    assert_int_equal(diff.height, 180);
    long marked = 0, grey = 0;
    for (int y = 0; y < 180; y++)
        for (int x = 0; x < 320; x++) {
            const uint8_t *p = gs_image_pixel(&diff, x, y);
            assert_int_equal(p[3], 255);
            if (p[0] == 255 && p[2] == 0 && p[1] <= 210) {
                marked++;
                assert_int_equal(y, 120);
            } else if (p[0] == p[1] && p[1] == p[2]) {
                grey++;
            }
        }
    assert_int_equal(marked, r.diff_pixels);
    assert_int_equal(grey, 320 * 180 - 320);
    gs_image_free(&diff);
    gs_image_free(&b);

    synth_or_fail(&b, (synth_desc){.water_db = 3});
    assert_int_equal(gs_image_compare(&a, &b, NULL, &r, &diff, NULL), 0);
    const uint8_t *sea = gs_image_pixel(&diff, 10, 170);
    assert_int_equal(sea[0], 120);
    assert_int_equal(sea[1], 190);
    assert_int_equal(sea[2], 255);
    const uint8_t *sky = gs_image_pixel(&diff, 10, 10);
    assert_true(sky[0] == sky[1] && sky[1] == sky[2]);
    gs_image_free(&diff);
    gs_image_free(&a);
    gs_image_free(&b);
}

static void bad_input_is_refused(void **state)
{
    (void)state;
    gs_image a, b, diff;
    synth_or_fail(&a, (synth_desc){0});
    synth_or_fail(&b, (synth_desc){.height = 182});
    gs_compare_result r;
    gs_error err = {0};
    assert_int_equal(gs_image_compare(&a, &b, NULL, &r, &diff, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_non_null(strstr(err.message, "320x180"));
    assert_non_null(strstr(err.message, "320x182"));
    assert_null(diff.rgba);
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_image_compare(&a, &a, &(gs_compare_desc){.threshold = 1.5}, &r, NULL, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.key, "threshold");
    assert_int_equal(gs_image_compare(&a, &a, &(gs_compare_desc){.max_diff_ratio = -0.1}, &r, NULL, &err), -1);
    assert_string_equal(err.key, "max_diff_ratio");
    assert_int_equal(gs_image_compare(&a, &a, &(gs_compare_desc){.max_phash_distance = 65}, &r, NULL, &err), -1);
    assert_string_equal(err.key, "max_phash_distance");
    gs_image_free(&a);
    gs_image_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reencoded_frame_passes),
        cmocka_unit_test(thin_line_fails_while_phash_is_blind),
        cmocka_unit_test(allowances_are_inclusive),
        cmocka_unit_test(hidden_cable_fails),
        cmocka_unit_test(moved_float_fails),
        cmocka_unit_test(water_colour_shift_is_reported),
        cmocka_unit_test(yiq_distance_matches_closed_forms),
        cmocka_unit_test(diff_image_marks_the_counted_pixels),
        cmocka_unit_test(bad_input_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
