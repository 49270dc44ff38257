/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The renderer's CPU geometry (src/render/build.c) without a GL context: line quads and their
 * coverage parameters, joins, dashes, clipping of far-away points, pixel snapping, rectangle,
 * convex and general polygon fills, and the merging of operations. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "render/build.h"
#include "render/shaders.h"

enum { W = 200, H = 100 };

static const fr_rgba BLUE = {0, 0, 255, 255};

static fr_draw_cmd stroke(const float *xy, size_t n, float width)
{
    fr_draw_cmd c;
    memset(&c, 0, sizeof c);
    c.kind = FR_DRAW_STROKE;
    c.xy_px = xy;
    c.n_points = n;
    c.stroke.width_px = width;
    c.stroke.color = BLUE;
    return c;
}

static fr_draw_cmd fill(const float *xy, size_t n)
{
    fr_draw_cmd c;
    memset(&c, 0, sizeof c);
    c.kind = FR_DRAW_FILL;
    c.xy_px = xy;
    c.n_points = n;
    c.fill = BLUE;
    return c;
}

static void build(rbuild *b, const fr_draw_cmd *c)
{
    fr_error e;
    fr_error_clear(&e);
    assert_int_equal(rbuild_command(b, c, W, H, NULL, NULL, &e), FR_OK);
}

/* Bounding box of vertices [first, first + count). */
static void bounds(const rbuild *b, size_t first, size_t count, double box[4])
{
    box[0] = box[1] = INFINITY, box[2] = box[3] = -INFINITY;
    for (size_t i = first; i < first + count; i++) {
        box[0] = fmin(box[0], b->v[i].x), box[1] = fmin(box[1], b->v[i].y);
        box[2] = fmax(box[2], b->v[i].x), box[3] = fmax(box[3], b->v[i].y);
    }
}

/* One segment: one quad drawn straight (no max accumulation), reaching hw + 0.5625 px across
 * and 0.5625 px past each butt end; the fragment shader gets the segment and the half width. */
static void single_segment_is_one_direct_quad(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {10, 20, 50, 20};
    fr_draw_cmd c = stroke(xy, 2, 2);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].kind, ROP_STROKE_DIRECT);
    assert_int_equal(b.ops[0].count, 6);
    assert_int_equal(b.ops[0].sx, 0);
    assert_int_equal(b.ops[0].sw, W);
    double box[4];
    bounds(&b, b.ops[0].first, 6, box);
    assert_float_equal(box[0], 9.4375, 1e-6);
    assert_float_equal(box[2], 50.5625, 1e-6);
    assert_float_equal(box[1], 18.4375, 1e-6);
    assert_float_equal(box[3], 21.5625, 1e-6);
    const rvertex *v = &b.v[0];
    assert_float_equal(v->p[0], 10, 0);
    assert_float_equal(v->p[2], 50, 0);
    assert_float_equal(v->q[0], 1, 0);   /* half width */
    assert_float_equal(v->q[1], 1, 0);   /* full alpha */
    assert_float_equal(v->q[2], 0, 0);   /* butt start */
    assert_float_equal(v->q[3], 0, 0);   /* butt end */
    assert_float_equal(v->mode, FR_MODE_STROKE, 0);
    assert_int_equal(v->rgba[2], 255);
    rbuild_free(&b);
}

/* A polyline: one quad per segment with round ends at the interior join only, accumulated
 * with max and composited over the 32-px tiles it touches. */
static void polyline_joins_round_and_composites_tiles(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {10, 10, 60, 10, 60, 80};
    fr_draw_cmd c = stroke(xy, 3, 3);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    const rop *o = &b.ops[0];
    assert_int_equal(o->kind, ROP_STROKE_MAX);
    assert_int_equal(o->count, 12);
    assert_float_equal(b.v[o->first].q[2], 0, 0);
    assert_float_equal(b.v[o->first].q[3], 1, 0);
    assert_float_equal(b.v[o->first + 6].q[2], 1, 0);
    assert_float_equal(b.v[o->first + 6].q[3], 0, 0);
    /* tiles: x 0..64 (2 tiles) on rows 0..2 (y 0..96): at least the corner's 2 x 3 tiles and
     * nothing right of x = 96 */
    assert_true(o->count3 >= 6 && o->count3 % 6 == 0);
    double box[4];
    bounds(&b, o->first3, o->count3, box);
    assert_true(box[2] <= 96);
    assert_true(box[0] >= 0);
    rbuild_free(&b);
}

/* Dashes 10 on, 10 off along a 100-px line: five pieces at 0, 20, ..., 80. */
static void dashes_cut_the_line(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {20, 50, 120, 50};
    fr_draw_cmd c = stroke(xy, 2, 2);
    c.stroke.n_dash = 2;
    c.stroke.dash_px[0] = 10, c.stroke.dash_px[1] = 10;
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].count, 5 * 6);
    for (int k = 0; k < 5; k++) {
        const rvertex *v = &b.v[b.ops[0].first + 6 * (size_t)k];
        assert_float_equal(v->p[0], 20 + 20 * k, 1e-4);
        assert_float_equal(v->p[2], 30 + 20 * k, 1e-4);
        assert_float_equal(v->p[1], 50, 0);
    }
    /* a pattern shorter than a pixel is drawn solid; one whose first dash is empty not at all */
    rbuild_reset(&b);
    c.stroke.dash_px[0] = 0.2f, c.stroke.dash_px[1] = 0.3f;
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].count, 6);
    rbuild_reset(&b);
    c.stroke.dash_px[0] = 0, c.stroke.dash_px[1] = 5;
    build(&b, &c);
    assert_int_equal(b.n_ops, 0);
    rbuild_free(&b);
}

/* A line from -1e30 to 1e30 is clipped to the canvas plus hw + 2 px, keeping its exact y;
 * a line wholly outside and a transparent one add nothing. */
static void far_points_are_clipped(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {-1e30f, 33.25f, 1e30f, 33.25f};
    fr_draw_cmd c = stroke(xy, 2, 2);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    const rvertex *v = &b.v[b.ops[0].first];
    assert_float_equal(v->p[0], -3, 0);
    assert_float_equal(v->p[2], W + 3, 0);
    assert_float_equal(v->p[1], 33.25, 0);
    assert_float_equal(v->p[3], 33.25, 0);
    rbuild_reset(&b);
    const float out[] = {-50, -50, -10, -40};
    c = stroke(out, 2, 2);
    build(&b, &c);
    assert_int_equal(b.n_ops, 0);
    c = stroke(xy, 2, 2);
    c.stroke.color.a = 0;
    build(&b, &c);
    assert_int_equal(b.n_ops, 0);
    /* the command's clip rectangle becomes the scissor box */
    c = stroke(xy, 2, 2);
    c.clipped = true;
    c.clip = (fr_rect_px){20.5f, 10, 80, 60.2f};
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].sx, 20);
    assert_int_equal(b.ops[0].sy, 10);
    assert_int_equal(b.ops[0].sw, 60);
    assert_int_equal(b.ops[0].sh, 51);
    rbuild_free(&b);
}

/* NaN breaks a polyline into pieces that do not join; sub-pixel widths draw 1 px wide at
 * reduced alpha. */
static void nan_breaks_and_thin_lines(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {10, 10, 40, 10, NAN, NAN, 60, 10, 90, 10};
    fr_draw_cmd c = stroke(xy, 5, 0.25f);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].count, 12);
    const rvertex *v0 = &b.v[b.ops[0].first], *v1 = v0 + 6;
    assert_float_equal(v0->q[0], 0.5, 0);
    assert_float_equal(v0->q[1], 0.25, 1e-7);
    assert_float_equal(v0->q[3], 0, 0); /* the piece ends at the break: no round end */
    assert_float_equal(v1->q[2], 0, 0);
    assert_float_equal(v1->p[0], 60, 0);
    rbuild_free(&b);
}

/* Snapped strokes: whole-pixel widths, odd widths on pixel centres, square ends pushed out by
 * the half width. */
static void snapped_lines_sit_on_pixel_centres(void **state)
{
    (void)state;
    rbuild b = {0};
    const float xy[] = {10.2f, 30.3f, 70.7f, 30.3f};
    fr_draw_cmd c = stroke(xy, 2, 1.2f);
    c.stroke.snap = true;
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    const rvertex *v = &b.v[b.ops[0].first];
    assert_float_equal(v->p[1], 30.5, 0);
    assert_float_equal(v->p[0], 10.0, 0);  /* 10.5 - 0.5 */
    assert_float_equal(v->p[2], 71.0, 0);  /* 70.5 + 0.5 */
    assert_float_equal(v->q[0], 0.5, 0);
    rbuild_reset(&b);
    c.stroke.width_px = 2.4f; /* even: on pixel edges */
    build(&b, &c);
    v = &b.v[b.ops[0].first];
    assert_float_equal(v->p[1], 30, 0);
    assert_float_equal(v->q[0], 1, 0);
    rbuild_free(&b);
}

/* Axis-aligned rectangles: one exact-area quad, clipped to the canvas plus 2 px. */
static void rectangles(void **state)
{
    (void)state;
    rbuild b = {0};
    const float small[] = {10, 10, 30, 10, 30, 25, 10, 25};
    fr_draw_cmd c = fill(small, 4);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].kind, ROP_RECT);
    assert_int_equal(b.ops[0].count, 6);
    const rvertex *v = &b.v[0];
    assert_float_equal(v->mode, FR_MODE_RECT, 0);
    assert_float_equal(v->p[0], 10, 0);
    assert_float_equal(v->p[1], 10, 0);
    assert_float_equal(v->p[2], 30, 0);
    assert_float_equal(v->p[3], 25, 0);
    rbuild_reset(&b);
    /* the whole canvas and beyond: clipped to it plus 2 px */
    const float big[] = {-1e9f, -1e9f, 1e9f, -1e9f, 1e9f, 1e9f, -1e9f, 1e9f};
    c = fill(big, 4);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].kind, ROP_RECT);
    v = &b.v[0];
    assert_float_equal(v->p[0], -2, 0);
    assert_float_equal(v->p[3], H + 2, 0);
    /* two small rectangles in a row share a draw call */
    rbuild_reset(&b);
    c = fill(small, 4);
    build(&b, &c);
    build(&b, &c);
    assert_int_equal(b.n_ops, 2);
    rbuild_merge(&b);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].count, 12);
    rbuild_free(&b);
}

/* A convex polygon (a marker): an inset fan plus a ramp ring, no stencil. */
static void convex_polygon_without_stencil(void **state)
{
    (void)state;
    rbuild b = {0};
    const float diamond[] = {50, 20, 70, 40, 50, 60, 30, 40};
    fr_draw_cmd c = fill(diamond, 4);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    assert_int_equal(b.ops[0].kind, ROP_RECT);
    assert_false(b.has_polygon);
    assert_int_equal(b.ops[0].count, 3 * (4 - 2) + 6 * 4);
    /* the ring reaches half a pixel (times the mitre factor) past the corners, the fan is
     * inside the polygon */
    double box[4];
    bounds(&b, 0, b.ops[0].count, box);
    assert_true(box[0] < 30 && box[0] > 28.5);
    assert_true(box[2] > 70 && box[2] < 71.5);
    for (size_t i = 0; i < 6; i++) {
        assert_float_equal(b.v[i].mode, FR_MODE_RAMP, 0);
        assert_float_equal(b.v[i].q[0], 1, 0);
        assert_true(fabsf(b.v[i].x - 50) + fabsf(b.v[i].y - 40) < 20);
    }
    rbuild_free(&b);
}

/* A concave polygon takes the stencil path: fan, edge fringes, one cover quad over its box. */
static void concave_polygon_uses_stencil(void **state)
{
    (void)state;
    rbuild b = {0};
    const float arrow[] = {20, 20, 80, 20, 50, 40, 80, 80, 20, 80};
    fr_draw_cmd c = fill(arrow, 5);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    const rop *o = &b.ops[0];
    assert_int_equal(o->kind, ROP_POLYGON);
    assert_true(b.has_polygon);
    assert_int_equal(o->count, 3 * (5 - 2));
    assert_int_equal(o->count2, 6 * 5);
    assert_int_equal(o->count3, 6);
    double box[4];
    bounds(&b, o->first3, o->count3, box);
    assert_float_equal(box[0], 19, 1e-6);
    assert_float_equal(box[1], 19, 1e-6);
    assert_float_equal(box[2], 81, 1e-6);
    assert_float_equal(box[3], 81, 1e-6);
    rbuild_free(&b);
}

/* A polygon with far-away vertices is clipped before it reaches the rasteriser: every vertex
 * lies within the canvas plus the 2-px margin (plus the 1-px fringe). */
static void far_polygon_is_clipped(void **state)
{
    (void)state;
    rbuild b = {0};
    const float tri[] = {-1e20f, 50, 1e20f, -1e19f, 1e20f, 1e19f, 100, 60};
    fr_draw_cmd c = fill(tri, 4);
    build(&b, &c);
    assert_int_equal(b.n_ops, 1);
    double box[4];
    bounds(&b, 0, b.n_v, box);
    assert_true(box[0] >= -2 - 1.5 && box[2] <= W + 2 + 1.5);
    assert_true(box[1] >= -2 - 1.5 && box[3] <= H + 2 + 1.5);
    /* entirely off the canvas: nothing */
    rbuild_reset(&b);
    const float off[] = {-100, -100, -50, -100, -70, -20};
    c = fill(off, 3);
    build(&b, &c);
    assert_int_equal(b.n_ops, 0);
    rbuild_free(&b);
}

/* The stroke shader's coverage (shaders.h) at pixel centre (px, py) of a segment vertex. */
static double stroke_coverage(const rvertex *v, double px, double py)
{
    double ax = v->p[0], ay = v->p[1], dx = v->p[2] - ax, dy = v->p[3] - ay;
    double len = hypot(dx, dy), ux = len > 0 ? dx / len : 1, uy = len > 0 ? dy / len : 0;
    double apx = px - ax, apy = py - ay, t = apx * ux + apy * uy;
    double dist = fabs(ux * apy - uy * apx);
    bool r0 = v->q[2] > 0.5, r1 = v->q[3] > 0.5;
    if ((t < 0 && r0) || (t > len && r1)) {
        double tc = fmin(fmax(t, 0), len);
        dist = hypot(px - (ax + ux * tc), py - (ay + uy * tc));
    }
    double cov = fmin(fmax(v->q[0] + 0.5 - dist, 0), 1) * v->q[1];
    if (!r0)
        cov *= fmin(fmax(t + 0.5, 0), 1);
    if (!r1)
        cov *= fmin(fmax(len - t + 0.5, 0), 1);
    return cov;
}

/* Twice the signed area of (a, b, p): which side of a->b p lies on. */
static double side(const rvertex *a, const rvertex *b, double px, double py)
{
    return (b->x - a->x) * (py - a->y) - (b->y - a->y) * (px - a->x);
}

/* Every pixel centre a segment covers at all lies inside its quad, with room for the
 * rasteriser's vertex snapping (1/256 px): the quad is tight, never short. Widths and angles
 * as charts draw them, butt and round ends. */
static void stroke_quads_hold_all_coverage(void **state)
{
    (void)state;
    const float widths[] = {0.5f, 1, 1.5f, 2, 2.5f, 3, 4.5f};
    int checked = 0;
    for (size_t wi = 0; wi < sizeof widths / sizeof widths[0]; wi++)
        for (int k = 0; k < 24; k++) {
            double ang = k * 0.2618 + 0.05, l = 7.3 + k;
            float xy[6] = {60.3f, 50.7f, (float)(60.3 + l * cos(ang)), (float)(50.7 + l * sin(ang)),
                           (float)(60.3 + l * cos(ang) + 9), (float)(50.7 + l * sin(ang) - 4)};
            rbuild b = {0};
            fr_draw_cmd c = stroke(xy, k % 2 ? 3 : 2, widths[wi]);
            build(&b, &c);
            for (size_t q = 0; q < b.n_ops; q++) {
                const rop *o = &b.ops[q];
                if (o->kind != ROP_STROKE_DIRECT && o->kind != ROP_STROKE_MAX)
                    continue;
                for (size_t i = o->first; i + 5 < o->first + o->count + 1; i += 6) {
                    const rvertex *v = &b.v[i]; /* two triangles: 0 1 2, 0 2 3 of the quad */
                    const rvertex *c4[4] = {&v[0], &v[1], &v[2], &v[5]};
                    for (int py = 0; py < H; py++)
                        for (int px = 0; px < W; px++) {
                            double x = px + 0.5, y = py + 0.5;
                            if (stroke_coverage(v, x, y) <= 0)
                                continue;
                            checked++;
                            double s0 = side(c4[0], c4[1], x, y);
                            for (int e = 0; e < 4; e++) {
                                double se = side(c4[e], c4[(e + 1) % 4], x, y);
                                double edge = hypot(c4[(e + 1) % 4]->x - c4[e]->x,
                                                    c4[(e + 1) % 4]->y - c4[e]->y);
                                /* same side as the others, by more than the snapping */
                                assert_true(se * (s0 >= 0 ? 1 : -1) > edge / 256.0);
                            }
                        }
                }
            }
            rbuild_free(&b);
        }
    assert_true(checked > 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(single_segment_is_one_direct_quad),
        cmocka_unit_test(stroke_quads_hold_all_coverage),
        cmocka_unit_test(polyline_joins_round_and_composites_tiles),
        cmocka_unit_test(dashes_cut_the_line),
        cmocka_unit_test(far_points_are_clipped),
        cmocka_unit_test(nan_breaks_and_thin_lines),
        cmocka_unit_test(snapped_lines_sit_on_pixel_centres),
        cmocka_unit_test(rectangles),
        cmocka_unit_test(convex_polygon_without_stencil),
        cmocka_unit_test(concave_polygon_uses_stencil),
        cmocka_unit_test(far_polygon_is_clipped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
