/* fuzz_png: a PNG image as `glidesim hash`, `compare` and `golden` read it,
 * then both of its hashes. */
#include <stdio.h>

#include "../imgcheck/hash.h"
#include "../imgcheck/image.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_temp(data, size, ".png");
    if (!path) return 0;
    gs_image img;
    gs_error err = {0};
    if (gs_image_load_png(&img, path, &err) == 0) {
        (void)gs_image_exact_hash(&img);
        (void)gs_image_phash(&img);
        gs_image_free(&img);
    }
    remove(path);
    return 0;
}
