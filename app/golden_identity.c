/* golden_identity: see golden_identity.h. */
#include "golden_identity.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include <stdio.h>
#include <string.h>

/* "... Mesa 22.3.6 ..." -> "22.3.6"; "" when the word is absent. */
static void version_after(const char *s, const char *word, char *out, size_t size)
{
    out[0] = '\0';
    const char *p = strstr(s, word);
    if (!p) return;
    p += strlen(word);
    while (*p == ' ') p++;
    size_t n = 0;
    while (p[n] && (p[n] == '.' || (p[n] >= '0' && p[n] <= '9')) && n + 1 < size) n++;
    snprintf(out, size, "%.*s", (int)n, p);
}

void gs_golden_identity_from_renderer(gs_golden_identity *id, const gs_renderer *r, gs_gl_backend backend)
{
    memset(id, 0, sizeof *id);
    snprintf(id->gl_renderer, sizeof id->gl_renderer, "%s", gs_renderer_gl_renderer(r));
    snprintf(id->gl_version, sizeof id->gl_version, "%s", gs_renderer_gl_version(r));
    version_after(id->gl_version, "Mesa", id->mesa, sizeof id->mesa);
    version_after(id->gl_renderer, "LLVM", id->llvm, sizeof id->llvm);
    snprintf(id->backend, sizeof id->backend, "%s", backend == GS_GL_BACKEND_EGL ? "egl" : "osmesa");
    id->msaa = gs_renderer_samples(r);
    snprintf(id->antialias, sizeof id->antialias, "%s", gs_aa_mode_name(gs_renderer_aa(r)));
}

int gs_golden_identity_equal(const gs_golden_identity *a, const gs_golden_identity *b)
{
    return !strcmp(a->gl_renderer, b->gl_renderer) && !strcmp(a->gl_version, b->gl_version) &&
           !strcmp(a->backend, b->backend) && a->msaa == b->msaa && !strcmp(a->antialias, b->antialias);
}

void gs_golden_identity_print(const gs_golden_identity *id, const char *label)
{
    printf("  %s: %s | %s | %s, %s, %d samples\n", label, id->gl_renderer, id->gl_version, id->backend, id->antialias,
           id->msaa);
}

#endif
