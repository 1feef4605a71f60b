/* post_aa: render targets, resolve and the final pass (see post_aa.h). */
#include <string.h>

#include "gl_util.h"
#include "post_aa.h"

int gs_aa_mode_parse(const char *name, gs_aa_mode *out)
{
    if (!name || !name[0] || !strcmp(name, "fxaa"))
        *out = GS_AA_FXAA;
    else if (!strcmp(name, "msaa"))
        *out = GS_AA_MSAA;
    else if (!strcmp(name, "none"))
        *out = GS_AA_NONE;
    else
        return -1;
    return 0;
}

const char *gs_aa_mode_name(gs_aa_mode mode)
{
    return mode == GS_AA_MSAA ? "msaa" : mode == GS_AA_NONE ? "none" : "fxaa";
}

static GLuint make_renderbuffer(int samples, GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    return rb;
}

static int check_fbo(const char *what, gs_error *err)
{
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) return 0;
    return gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render", "%s framebuffer incomplete", what);
}

int gs_post_make(gs_post *p, int w, int h, gs_aa_mode mode, int msaa_samples, gs_error *err)
{
    memset(p, 0, sizeof *p);
    p->width = w, p->height = h;
    p->mode = mode == GS_AA_DEFAULT ? GS_AA_FXAA : mode;
    p->samples = 1;
    if (p->mode == GS_AA_MSAA) {
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        int want = msaa_samples > 0 ? msaa_samples : 4;
        p->samples = want < max_samples ? want : max_samples;
        if (p->samples < 2) p->mode = GS_AA_NONE, p->samples = 1;
    }
    /* the scene texture: drawn into directly, or the MSAA resolve target */
    glGenTextures(1, &p->tex_scene);
    glBindTexture(GL_TEXTURE_2D, p->tex_scene);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glGenFramebuffers(1, &p->fbo_scene);
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo_scene);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, p->tex_scene, 0);
    if (p->mode != GS_AA_MSAA) {
        p->rb_depth = make_renderbuffer(0, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, p->rb_depth);
    }
    if (check_fbo("scene", err)) return -1;
    if (p->mode == GS_AA_MSAA) {
        glGenFramebuffers(1, &p->fbo_ms);
        glBindFramebuffer(GL_FRAMEBUFFER, p->fbo_ms);
        p->rb_ms_color = make_renderbuffer(p->samples, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p->rb_ms_color);
        p->rb_ms_depth = make_renderbuffer(p->samples, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, p->rb_ms_depth);
        if (check_fbo("multisampled", err)) return -1;
    }
    glGenFramebuffers(1, &p->fbo_out);
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo_out);
    p->rb_out = make_renderbuffer(0, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p->rb_out);
    if (check_fbo("output", err)) return -1;
    if (!(p->prog = gs_gl_program_make("post.vert.glsl", "post_aa.frag.glsl", err))) return -1;
    glUseProgram(p->prog);
    glUniform1i(glGetUniformLocation(p->prog, "u_src"), 0);
    p->u_size = glGetUniformLocation(p->prog, "u_size");
    glGenVertexArrays(1, &p->vao);
    return 0;
}

void gs_post_free(gs_post *p)
{
    GLuint fb[3] = {p->fbo_scene, p->fbo_ms, p->fbo_out};
    GLuint rb[4] = {p->rb_depth, p->rb_ms_color, p->rb_ms_depth, p->rb_out};
    glDeleteFramebuffers(3, fb);
    glDeleteRenderbuffers(4, rb);
    if (p->tex_scene) glDeleteTextures(1, &p->tex_scene);
    if (p->prog) glDeleteProgram(p->prog);
    if (p->vao) glDeleteVertexArrays(1, &p->vao);
    memset(p, 0, sizeof *p);
}

void gs_post_begin(const gs_post *p)
{
    glBindFramebuffer(GL_FRAMEBUFFER, p->mode == GS_AA_MSAA ? p->fbo_ms : p->fbo_scene);
    glViewport(0, 0, p->width, p->height);
}

/* The copy, flipped to top row first, is a blit (nearest, same size: exact);
 * the anti-aliasing pass then redraws only the pixels on edges. A shader
 * doing both (copy where flat) cost llvmpipe about 0.3 s of CPU a frame at
 * 1280 x 720, since every pixel ran the whole edge search under a mask. */
static int pass_and_read(const gs_post *p, uint8_t *rgba, gs_error *err)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, p->fbo_scene);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, p->fbo_out);
    glBlitFramebuffer(0, 0, p->width, p->height, 0, p->height, p->width, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo_out);
    glViewport(0, 0, p->width, p->height);
    if (p->mode == GS_AA_FXAA) {
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glUseProgram(p->prog);
        glUniform2i(p->u_size, p->width, p->height);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, p->tex_scene);
        glBindVertexArray(p->vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glEnable(GL_DEPTH_TEST);
    }
    gs_frame_profile_mark(p->profile, GS_STAGE_POST);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, p->width, p->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    GLenum e = glGetError();
    gs_frame_profile_mark(p->profile, GS_STAGE_READBACK);
    if (e != GL_NO_ERROR) return gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "OpenGL error 0x%x while drawing", e);
    return 0;
}

int gs_post_finish(const gs_post *p, uint8_t *rgba, gs_error *err)
{
    if (p->mode == GS_AA_MSAA) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, p->fbo_ms);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, p->fbo_scene);
        glBlitFramebuffer(0, 0, p->width, p->height, 0, 0, p->width, p->height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    return pass_and_read(p, rgba, err);
}

int gs_post_apply(const gs_post *p, const uint8_t *rgba_in, uint8_t *rgba_out, gs_error *err)
{
    /* rows given top first land bottom-up in the texture, as a rendered
     * frame's do; the pass flips them back */
    glBindTexture(GL_TEXTURE_2D, p->tex_scene);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int y = 0; y < p->height; y++)
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, p->height - 1 - y, p->width, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                        rgba_in + (size_t)y * (size_t)p->width * 4);
    return pass_and_read(p, rgba_out, err);
}
