/* cmd_hash: `glidesim hash IMAGE.png...` prints, per image, the exact hash of
 * its decoded pixels and its perceptual hash (definitions in imgcheck/hash.h),
 * one line each:  xxh3-128:<32 hex> phash:<16 hex> <path>  or, with --json,
 * one JSON document. Every image is decoded before anything is printed, so a
 * bad file gives exit status 2 and no partial output. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "../scene/json_write.h"
#include "hash.h"

typedef struct hash_row {
    const char *path;
    int width, height;
    char exact[33], phash[17];
} hash_row;

static void hash_usage(FILE *f)
{
    fprintf(f, "usage: glidesim hash [--json] IMAGE.png...\n\n"
               "Per image: the exact hash of the decoded pixels (" GS_EXACT_HASH_NAME " of width and height as\n"
               "uint32 little-endian, then the RGBA8 rows top to bottom; not of the PNG bytes) and the\n"
               "64-bit DCT perceptual hash, as lines\n"
               "  " GS_EXACT_HASH_NAME ":<32 hex> " GS_PHASH_NAME ":<16 hex> <path>\n"
               "  --json   one JSON document instead\n"
               "exit status: 0 all hashed, 2 bad input (nothing is printed then)\n");
}

static void print_json(const hash_row *rows, int n)
{
    gs_json j;
    gs_json_init(&j, stdout, 0);
    gs_json_object_begin(&j);
    gs_json_member_string(&j, "program", "glidesim");
    gs_json_member_string(&j, "version", GLIDESIM_VERSION);
    gs_json_member_string(&j, "exact_hash",
                          GS_EXACT_HASH_NAME " of uint32le width, uint32le height, RGBA8 rows top-down");
    gs_json_member_string(&j, "perceptual_hash", GS_PHASH_NAME ": 64-bit DCT pHash of 32x32 area-averaged BT.601 luma");
    gs_json_key(&j, "images");
    gs_json_array_begin(&j);
    for (int i = 0; i < n; i++) {
        gs_json_object_begin(&j);
        gs_json_member_string(&j, "path", rows[i].path);
        gs_json_member_int(&j, "width", rows[i].width);
        gs_json_member_int(&j, "height", rows[i].height);
        gs_json_member_string(&j, "exact", rows[i].exact);
        gs_json_member_string(&j, "phash", rows[i].phash);
        gs_json_object_end(&j);
    }
    gs_json_array_end(&j);
    gs_json_object_end(&j);
    fputc('\n', stdout);
}

static int hash_one(const char *path, hash_row *row)
{
    gs_image img;
    gs_error err = {0};
    if (gs_image_load_png(&img, path, &err)) {
        char msg[1200];
        gs_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "glidesim hash: %s\n", msg);
        return -1;
    }
    row->path = path;
    row->width = img.width;
    row->height = img.height;
    gs_exact_hash_hex(gs_image_exact_hash(&img), row->exact);
    gs_phash_hex(gs_image_phash(&img), row->phash);
    gs_image_free(&img);
    return 0;
}

int gs_cmd_hash(int argc, char **argv)
{
    int json = 0, first = 1;
    for (; first < argc && argv[first][0] == '-' && argv[first][1]; first++) {
        if (!strcmp(argv[first], "--")) {
            first++;
            break;
        }
        if (!strcmp(argv[first], "--help") || !strcmp(argv[first], "-h")) {
            hash_usage(stdout);
            return 0;
        }
        if (!strcmp(argv[first], "--json")) {
            json = 1;
            continue;
        }
        fprintf(stderr, "glidesim hash: unknown option '%s'\n", argv[first]);
        hash_usage(stderr);
        return 2;
    }
    int n = argc - first;
    if (n <= 0) {
        fprintf(stderr, "glidesim hash: no image given\n");
        hash_usage(stderr);
        return 2;
    }
    hash_row *rows = calloc((size_t)n, sizeof *rows);
    if (!rows) return 1;
    int bad = 0;
    for (int i = 0; i < n; i++)
        if (hash_one(argv[first + i], &rows[i])) bad++;
    if (!bad) {
        if (json)
            print_json(rows, n);
        else
            for (int i = 0; i < n; i++)
                printf(GS_EXACT_HASH_NAME ":%s " GS_PHASH_NAME ":%s %s\n", rows[i].exact, rows[i].phash, rows[i].path);
    }
    free(rows);
    return bad ? 2 : 0;
}
