/* golden_identity: which renderer made a set of frames (GL_RENDERER,
 * GL_VERSION with the Mesa and LLVM versions, backend, anti-aliasing and MSAA samples). When a
 * run's identity equals its baseline's, llvmpipe is deterministic and exact
 * hashes must match; otherwise pixels may legitimately move. */
#ifndef GS_GOLDEN_IDENTITY_H
#define GS_GOLDEN_IDENTITY_H

#include "golden_config.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include "render.h"

typedef struct gs_golden_identity {
    char gl_renderer[256], gl_version[256], mesa[64], llvm[64], backend[16];
    int msaa;
    char antialias[8]; /* fxaa | msaa | none (render/post_aa.h) */
} gs_golden_identity;

void gs_golden_identity_from_renderer(gs_golden_identity *id, const gs_renderer *r, gs_gl_backend backend);
/* Mesa and LLVM are parts of the GL strings, so they are not compared twice. */
int gs_golden_identity_equal(const gs_golden_identity *a, const gs_golden_identity *b);
/* "  LABEL: renderer | version | backend, N samples" on stdout. */
void gs_golden_identity_print(const gs_golden_identity *id, const char *label);

#endif
#endif
