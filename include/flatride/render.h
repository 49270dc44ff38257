/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/render.h - draws a display list (draw.h) into an RGB image (image.h) with OpenGL
 * 3.3 core through an off-screen context (OSMesa today), FreeType text and coverage-based
 * anti-aliasing.
 *
 * Create one renderer per process and reuse it for every figure: the GL context, shaders,
 * framebuffer, glyph atlas and buffers are made once and reused (buffers only grow). A
 * renderer is not thread-safe. Costs on llvmpipe (2 cores): creation 30-60 ms CPU; the first
 * figure of a process another 30-50 ms (llvmpipe compiles a few shader variants on first use,
 * the framebuffer is touched for the first time); later figures of the standard chart about
 * 7 ms CPU plus the PNG encode (about 14 ms). Mesa's shader cache (default under
 * $HOME/.cache, or MESA_SHADER_CACHE_DIR) makes later processes start faster, and so does
 * the renderer's own cache of linked programs ($XDG_CACHE_HOME/flatride/programs, or
 * FLATRIDE_CACHE_DIR; "off" disables it); so does GLIBC_TUNABLES=glibc.malloc.hugetlb=1
 * (fewer page faults in llvmpipe's buffers), which the flatride command sets for itself.
 * libOSMesa is opened with dlopen by the first fr_renderer_create, not at program start. Output is deterministic: the same display list gives the
 * same pixels, in one process and across processes, on one machine and driver.
 *
 * Drawing model (all coordinates in image pixels, y down, see draw.h):
 *  - strokes: coverage from the distance to each segment (about 1 px of anti-aliased
 *    fringe); a polyline's coverage is accumulated with a max so joins and dense curves do
 *    not darken, then composited once with its colour; round joins, butt caps (square caps
 *    for `snap` strokes, which land 1-px axis lines on pixel centres); dashes continue along
 *    the polyline; NaN/inf points break it; segments are clipped in float to the canvas/clip
 *    rect before drawing, so far-away coordinates are harmless.
 *  - fills: even-odd polygons with an anti-aliased edge (about 1 px, box-filter coverage of
 *    the distance to the nearest edge); axis-aligned rectangles get exact area coverage
 *    (pixel-exact on integer edges). Convex polygons (markers) take a cheaper path with the
 *    same edge coverage; others use the stencil.
 *  - text: hinted FreeType glyphs from fr_text_shape at integer positions, alpha-blended;
 *    rotation 90 rotates glyph quads (exact).
 */
#ifndef FLATRIDE_RENDER_H
#define FLATRIDE_RENDER_H

#include "flatride/draw.h"
#include "flatride/image.h"
#include "flatride/status.h"
#include "flatride/text.h"

typedef struct fr_renderer fr_renderer;

typedef struct fr_renderer_options {
    const char *fonts_dir; /* directory with fonts.manifest; NULL = fr_data_dir()/fonts */
} fr_renderer_options;

/* Create the GL context, compile shaders, load fonts. opts may be NULL (all defaults).
 * Returns NULL and sets err when the context, a shader or the fonts fail. The caller owns
 * the result (fr_renderer_destroy). */
fr_renderer *fr_renderer_create(const fr_renderer_options *opts, fr_error *err);
void fr_renderer_destroy(fr_renderer *r); /* NULL is a no-op */

/* Draw dl into out, which the caller owns (from fr_image_create, any size): it is resized
 * to the display list's size, reusing its buffer when large enough. Any GL failure
 * (incomplete framebuffer, GL error, size above the driver's limit) or a failed display
 * list is an error and out's pixels are then unspecified - never a silent blank image. */
fr_status fr_renderer_draw(fr_renderer *r, const fr_drawlist *dl, fr_image *out,
                           fr_error *err);

/* The fontset the renderer draws with (for measuring text exactly as drawn). Owned by r. */
const fr_fontset *fr_renderer_fontset(const fr_renderer *r);

/* One line naming what changes the pixels: backend and driver with its LLVM version (not the
 * vector width), GL and Mesa versions, architecture, FreeType version and its pinned hinting
 * settings, font files and sha256s. Not libpng (pixels are compared decoded). Owned by r. */
const char *fr_renderer_fingerprint(const fr_renderer *r);

/* Time spent in the last fr_renderer_draw, for benchmarks (milliseconds, monotonic clock). */
typedef struct fr_render_timing {
    double setup_ms;    /* fr_renderer_create: context + shaders + fonts */
    double build_ms;    /* last draw: geometry and glyphs on the CPU */
    double gl_ms;       /* last draw: GL commands up to glFinish */
    double readback_ms; /* last draw: glReadPixels */
} fr_render_timing;
fr_render_timing fr_renderer_timing(const fr_renderer *r);

#endif
