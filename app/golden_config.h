/* golden_config: what the golden_*.c files of `glidesim golden` share before
 * anything else: whether the renderer's header is reachable (when a program
 * is built without gs_render these files compile to nothing) and the fixed
 * limits of a case. */
#ifndef GS_GOLDEN_CONFIG_H
#define GS_GOLDEN_CONFIG_H

#if defined(__has_include)
#if __has_include("render.h")
#define GS_GOLDEN_HAVE_RENDER 1
#endif
#endif

#define GS_GOLDEN_MAX_FRAMES 16

#endif
