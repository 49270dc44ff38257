/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private to src/render: turns display-list commands into vertices and a list of GL
 * operations on the CPU (no GL here, so it is testable and cheap to reason about).
 *
 * Every vertex carries its position in image pixels (y down) and two vec4 parameters whose
 * meaning depends on the operation (see the shaders in shaders.h).
 */
#ifndef FLATRIDE_RENDER_BUILD_H
#define FLATRIDE_RENDER_BUILD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "atlas.h"
#include "flatride/draw.h"
#include "flatride/text.h"

typedef struct rvertex {
    float x, y;
    float p[4];
    float q[4];
    uint8_t rgba[4]; /* colour of the command */
    float mode;      /* FR_MODE_* (shaders.h): how the fragment shader reads p and q */
} rvertex;

typedef enum rop_kind {
    ROP_STROKE_DIRECT, /* one segment: coverage blended straight into the image */
    ROP_STROKE_MAX,    /* max-accumulate coverage into alpha, then composite once */
    ROP_RECT,          /* rectangles (exact area) and convex polygons (ramp fringe) */
    ROP_POLYGON,       /* even-odd via stencil + anti-aliased fringe, composite once */
    ROP_TEXT           /* glyph quads from the atlas */
} rop_kind;

typedef struct rop {
    rop_kind kind;
    fr_rgba color;
    int sx, sy, sw, sh;   /* scissor in image pixels (y down == window y, see renderer) */
    size_t first, count;  /* vertices: segment quads / rect quad / fan / glyph quads */
    size_t first2, count2; /* POLYGON: edge fringe quads */
    size_t first3, count3; /* POLYGON: cover quad; STROKE_MAX: cover tiles (composite) */
} rop;

typedef struct rbuild {
    rvertex *v;
    size_t n_v, cap_v;
    rop *ops;
    size_t n_ops, cap_ops;
    fr_glyph_pos *glyphs;
    size_t cap_glyphs;
    double *poly, *poly2; /* polygon clipping scratch */
    size_t cap_poly, cap_poly2;
    fr_rgba color; /* colour given to new vertices */
    float mode;    /* mode given to new vertices */
    uint8_t *tiles; /* STROKE_MAX: tiles touched by the current polyline */
    size_t cap_tiles;
    int tiles_w, tiles_h;
    bool has_polygon; /* some operation uses the stencil */
} rbuild;

void rbuild_reset(rbuild *b);
void rbuild_free(rbuild *b);

/* Join consecutive operations that can share one draw call (same kind and scissor; GL
 * blends primitives in order, so the result is unchanged). */
void rbuild_merge(rbuild *b);

/* Append the geometry of one command for a width x height canvas. */
fr_status rbuild_command(rbuild *b, const fr_draw_cmd *cmd, int width_px, int height_px,
                         const fr_fontset *fs, fr_atlas *atlas, fr_error *err);

#endif
