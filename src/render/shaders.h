/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/render: GLSL 3.30 sources of the renderer's programs (see build.h for the
 * vertex parameters p and q of each kind of geometry). */
#ifndef FLATRIDE_RENDER_SHADERS_H
#define FLATRIDE_RENDER_SHADERS_H

/* Positions are image pixels with y down; mapping y to 2y/H - 1 puts image row 0 at the
 * bottom of GL's window space, which is the first row glReadPixels returns: memory comes out
 * top row first and gl_FragCoord.xy is the pixel centre in image coordinates. */
static const char fr_shader_vertex[] =
    "#version 330 core\n"
    "layout(location = 0) in vec2 a_pos;\n"
    "layout(location = 1) in vec4 a_p;\n"
    "layout(location = 2) in vec4 a_q;\n"
    "uniform vec2 u_size;\n"
    "flat out vec4 v_p;\n"
    "flat out vec4 v_q;\n"
    "out vec2 v_uv;\n"
    "void main() {\n"
    "    v_p = a_p;\n"
    "    v_q = a_q;\n"
    "    v_uv = a_p.xy;\n"
    "    gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);\n"
    "}\n";

/* Stroke segment: p = (a, b) ends, q = (half width, alpha scale, round start, round end).
 * Coverage is a 1-px box filter across the distance to the segment (or to the end point
 * for round ends); butt ends are filtered the same way along the segment. */
static const char fr_shader_stroke[] =
    "#version 330 core\n"
    "flat in vec4 v_p;\n"
    "flat in vec4 v_q;\n"
    "uniform vec4 u_color;\n"
    "out vec4 o_color;\n"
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
    "    float cov = clamp(v_q.x + 0.5 - dist, 0.0, 1.0);\n"
    "    if (v_q.z < 0.5) cov *= clamp(t + 0.5, 0.0, 1.0);\n"
    "    if (v_q.w < 0.5) cov *= clamp(len - t + 0.5, 0.0, 1.0);\n"
    "    o_color = vec4(u_color.rgb, u_color.a * v_q.y * cov);\n"
    "}\n";

/* Axis-aligned rectangle p = (x0, y0, x1, y1): exact area of the pixel inside it. */
static const char fr_shader_rect[] =
    "#version 330 core\n"
    "flat in vec4 v_p;\n"
    "uniform vec4 u_color;\n"
    "out vec4 o_color;\n"
    "void main() {\n"
    "    vec2 p = gl_FragCoord.xy;\n"
    "    vec2 e = max(min(p + 0.5, v_p.zw) - max(p - 0.5, v_p.xy), vec2(0.0));\n"
    "    o_color = vec4(u_color.rgb, u_color.a * e.x * e.y);\n"
    "}\n";

/* Polygon edge p = (a, b): coverage from the distance to the edge, on the inside
 * (u_inside = 1, pixel centre inside by the stencil) or the outside of the polygon. */
static const char fr_shader_fringe[] =
    "#version 330 core\n"
    "flat in vec4 v_p;\n"
    "uniform vec4 u_color;\n"
    "uniform float u_inside;\n"
    "out vec4 o_color;\n"
    "void main() {\n"
    "    vec2 p = gl_FragCoord.xy;\n"
    "    vec2 a = v_p.xy, d = v_p.zw - v_p.xy;\n"
    "    float t = clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);\n"
    "    float dist = length(p - (a + d * t));\n"
    "    float cov = u_inside > 0.5 ? clamp(0.5 + dist, 0.0, 1.0) : clamp(0.5 - dist, 0.0, 1.0);\n"
    "    o_color = vec4(0.0, 0.0, 0.0, u_color.a * cov);\n"
    "}\n";

static const char fr_shader_solid[] =
    "#version 330 core\n"
    "uniform vec4 u_color;\n"
    "out vec4 o_color;\n"
    "void main() { o_color = u_color; }\n";

/* Glyph quad: v_uv = atlas texel coordinates; quads sit on whole pixels, so every pixel
 * centre falls on a texel centre (exact copy of the hinted bitmap, also when rotated). */
static const char fr_shader_text[] =
    "#version 330 core\n"
    "in vec2 v_uv;\n"
    "uniform vec4 u_color;\n"
    "uniform sampler2D u_atlas;\n"
    "out vec4 o_color;\n"
    "void main() {\n"
    "    float c = texelFetch(u_atlas, ivec2(floor(v_uv)), 0).r;\n"
    "    o_color = vec4(u_color.rgb, u_color.a * c);\n"
    "}\n";

#endif
