/* fuzz_obj: a Wavefront OBJ model as the renderer reads assets/models. */
#include <stdlib.h>

#include "../render/obj_load.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_cstr(data, size);
    gs_mesh_data m;
    gs_error err = {0};
    if (gs_obj_parse(text, "fuzz.obj", &m, &err) == 0) gs_mesh_data_free(&m);
    free(text);
    return 0;
}
