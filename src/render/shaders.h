/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/render: GLSL 3.30 sources of the renderer's programs (see build.h for the
 * vertex parameters p and q of each kind of geometry). */
#ifndef FLATRIDE_RENDER_SHADERS_H
#define FLATRIDE_RENDER_SHADERS_H

/* Every vertex carries its command's colour (straight alpha), so that consecutive commands
 * of one kind share a draw call. Positions are image pixels with y down; mapping y to 2y/H - 1 puts image row 0 at the
 * bottom of GL's window space, which is the first row glReadPixels returns: memory comes out
 * top row first and gl_FragCoord.xy is the pixel centre in image coordinates. */
static const char fr_shader_vertex[] =
    "#version 330 core\n"
    "layout(location = 0) in vec2 a_pos;\n"
    "layout(location = 1) in vec4 a_p;\n"
    "layout(location = 2) in vec4 a_q;\n"
    "layout(location = 3) in vec4 a_color;\n"
    "layout(location = 4) in float a_mode;\n"
    "uniform vec2 u_size;\n"
    "flat out vec4 v_color;\n"
    "flat out float v_mode;\n"
    "flat out vec4 v_p;\n"
    "flat out vec4 v_q;\n"
    "out vec2 v_uv;\n"
    "void main() {\n"
    "    v_color = a_color;\n"
    "    v_mode = a_mode;\n"
    "    v_p = a_p;\n"
    "    v_q = a_q;\n"
    "    v_uv = a_p.xy;\n"
    "    gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);\n"
    "}\n";

/* Geometry kinds (rvertex.mode) and their programs. llvmpipe runs every branch of a shader
 * for every fragment (masked), so with one program for all kinds a stroke pixel paid for the
 * text fetch and the fill arithmetic too (100 one-pixel lines 800 px long: 7.2 ms with the
 * general program, 3.6 ms with a stroke-only one). Strokes, most of a chart's pixels, get a
 * program of their own; glyphs and fills share one ("shape"), since every program costs a
 * few shader variants per process (one chart: +12% time with text and fills apart, +4%
 * together); polygon fringes and solid passes have theirs. */
#define FR_MODE_STROKE 0.0f
#define FR_MODE_RECT 1.0f
#define FR_MODE_TEXT 2.0f
#define FR_MODE_FRINGE 3.0f
#define FR_MODE_SOLID 4.0f
#define FR_MODE_RAMP 5.0f

/* - stroke segment: p = (a, b) ends, q = (half width, alpha scale, round start, round end).
 *   Coverage is a 1-px box filter across the distance to the segment (or to the end point
 *   for round ends); butt ends are filtered the same way along the segment.
 * - rect: p = (x0, y0, x1, y1), exact area of the pixel inside it.
 * - text: v_uv = atlas texel coordinates; quads sit on whole pixels, so every pixel centre
 *   falls on a texel centre (exact copy of the hinted bitmap, also when rotated).
 * - fringe: polygon edge p = (a, b), coverage from the distance to the edge on the inside
 *   (u_inside = 1: pixel centre inside by the stencil) or the outside of the polygon.
 * - solid: full coverage.
 * - ramp: convex polygon pieces, p = (point on an edge line, outward unit normal), q.x =
 *   offset: coverage q.x minus the signed distance to the edge, from flat inputs only (an
 *   interpolated varying would depend on whether the CPU fuses llvmpipe's multiply-add). */
#define FR_FRAGMENT_HEAD                                                                     \
    "#version 330 core\n"                                                                    \
    "flat in vec4 v_p;\n"                                                                    \
    "flat in vec4 v_q;\n"                                                                    \
    "flat in vec4 v_color;\n"                                                                \
    "flat in float v_mode;\n"                                                                \
    "in vec2 v_uv;\n"                                                                        \
    "out vec4 o_color;\n"

static const char fr_shader_stroke[] =
    FR_FRAGMENT_HEAD
    "void main() {\n"
    "    vec2 p = gl_FragCoord.xy;\n"
    "    vec2 a = v_p.xy, d = v_p.zw - v_p.xy;\n"
    "    float len = length(d);\n"
    "    vec2 u = len > 0.0 ? d / len : vec2(1.0, 0.0);\n"
    "    vec2 ap = p - a;\n"
    "    float t = dot(ap, u);\n"
    "    float dist = abs(u.x * ap.y - u.y * ap.x);\n"
    "    if ((t < 0.0 && v_q.z > 0.5) || (t > len && v_q.w > 0.5))\n"
    "        dist = length(p - (a + u * clamp(t, 0.0, len)));\n"
    "    float cov = clamp(v_q.x + 0.5 - dist, 0.0, 1.0) * v_q.y;\n"
    "    if (v_q.z < 0.5) cov *= clamp(t + 0.5, 0.0, 1.0);\n"
    "    if (v_q.w < 0.5) cov *= clamp(len - t + 0.5, 0.0, 1.0);\n"
    "    o_color = vec4(v_color.rgb, v_color.a * cov);\n"
    "}\n";

/* Glyphs (text), rectangles (rect) and convex fills (solid interior, ramp edges): the kinds
 * that are not strokes. */
static const char fr_shader_shape[] =
    FR_FRAGMENT_HEAD
    "uniform sampler2D u_atlas;\n"
    "void main() {\n"
    "    vec2 p = gl_FragCoord.xy;\n"
    "    float cov = 1.0;\n"
    "    if (v_mode < 1.5) {\n"
    "        vec2 e = max(min(p + 0.5, v_p.zw) - max(p - 0.5, v_p.xy), vec2(0.0));\n"
    "        cov = e.x * e.y;\n"
    "    } else if (v_mode < 2.5) {\n"
    "        cov = texelFetch(u_atlas, ivec2(floor(v_uv)), 0).r;\n"
    "    } else if (v_mode > 4.5) {\n"
    "        cov = clamp(v_q.x - dot(p - v_p.xy, v_p.zw), 0.0, 1.0);\n"
    "    }\n"
    "    o_color = vec4(v_color.rgb, v_color.a * cov);\n"
    "}\n";

static const char fr_shader_fringe[] =
    FR_FRAGMENT_HEAD
    "uniform float u_inside;\n"
    "void main() {\n"
    "    vec2 p = gl_FragCoord.xy;\n"
    "    vec2 a = v_p.xy, d = v_p.zw - v_p.xy;\n"
    "    float t = clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);\n"
    "    float dist = length(p - (a + d * t));\n"
    "    float cov = u_inside > 0.5 ? clamp(0.5 + dist, 0.0, 1.0) : clamp(0.5 - dist, 0.0, 1.0);\n"
    "    o_color = vec4(v_color.rgb, v_color.a * cov);\n"
    "}\n";

/* Colour only (mode solid), for passes over large areas. */
static const char fr_shader_solid[] =
    "#version 330 core\n"
    "flat in vec4 v_color;\n"
    "out vec4 o_color;\n"
    "void main() { o_color = v_color; }\n";

#endif
