/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The shared display-list geometry (flatride/drawgeom.h): segment and polygon clipping against
 * an independent route (areas and hand-worked points), far-away coordinates, and the cutting
 * of stroke commands into pieces. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/drawgeom.h"

static const double LIM[4] = {0, 0, 100, 50};

static void segments(void **state)
{
    (void)state;
    double c0[2], c1[2], t0, t1;
    /* inside: untouched, exact ends */
    const double a[2] = {10, 10}, b[2] = {90, 40};
    assert_true(fr_clip_segment(LIM, a, b, c0, c1, &t0, &t1));
    assert_true(t0 == 0 && t1 == 1 && c0[0] == 10 && c1[1] == 40);
    /* across the left and right sides: y by similar triangles, x exactly on the sides */
    const double p[2] = {-50, 0}, q[2] = {150, 40};
    assert_true(fr_clip_segment(LIM, p, q, c0, c1, &t0, &t1));
    assert_true(c0[0] == 0 && c1[0] == 100);
    assert_float_equal(c0[1], 10, 1e-12);
    assert_float_equal(c1[1], 30, 1e-12);
    assert_float_equal(t0, 0.25, 1e-12);
    assert_float_equal(t1, 0.75, 1e-12);
    /* a horizontal line from -1e30 to 1e30 keeps its exact y */
    const double f0[2] = {-1e30, 33.3}, f1[2] = {1e30, 33.3};
    assert_true(fr_clip_segment(LIM, f0, f1, c0, c1, &t0, &t1));
    assert_true(c0[1] == 33.3 && c1[1] == 33.3 && c0[0] == 0 && c1[0] == 100);
    /* outside, and parallel outside */
    const double o0[2] = {-10, -10}, o1[2] = {-1, 60};
    assert_false(fr_clip_segment(LIM, o0, o1, c0, c1, &t0, &t1));
    const double h0[2] = {0, 60}, h1[2] = {100, 60};
    assert_false(fr_clip_segment(LIM, h0, h1, c0, c1, &t0, &t1));
}

static double area(const double *xy, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        s += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
    }
    return fabs(s) / 2;
}

/* A triangle larger than the window: the clipped area against the window's area minus the
 * corners the triangle leaves out, worked by hand. */
static void polygons(void **state)
{
    (void)state;
    size_t cap = 8, cap_spare = 0, n = 3;
    double *buf = malloc(cap * sizeof *buf), *spare = NULL;
    assert_non_null(buf);
    /* the triangle (0,0) (150,0) (0,75): inside the window it cuts off the corner above
     * the line y = 75 - x/2, i.e. the triangle (50,50) (100,25) (100,50) of area 625 */
    const double tri[6] = {0, 0, 150, 0, 0, 75};
    memcpy(buf, tri, sizeof tri);
    assert_true(fr_clip_polygon(LIM, &buf, &cap, &spare, &cap_spare, &n));
    assert_true(n >= 4);
    assert_float_equal(area(buf, n), 100 * 50 - 625, 1e-9);
    for (size_t i = 0; i < n; i++) {
        assert_true(buf[2 * i] >= 0 && buf[2 * i] <= 100);
        assert_true(buf[2 * i + 1] >= 0 && buf[2 * i + 1] <= 50);
    }
    /* a polygon of many vertices grows the buffers as needed: a 64-point zig-zag across the
     * top side keeps the area inside it */
    enum { Z = 64 };
    double zig[2 * (Z + 2)];
    for (int i = 0; i < Z; i++)
        zig[2 * i] = 100.0 * i / (Z - 1), zig[2 * i + 1] = i % 2 ? 60 : 40;
    zig[2 * Z] = 100, zig[2 * Z + 1] = 0;
    zig[2 * Z + 2] = 0, zig[2 * Z + 3] = 0;
    n = Z + 2;
    cap = 2 * n;
    free(buf);
    buf = malloc(cap * sizeof *buf);
    memcpy(buf, zig, sizeof zig);
    double full = area(zig, n);
    assert_true(fr_clip_polygon(LIM, &buf, &cap, &spare, &cap_spare, &n));
    double clipped = area(buf, n);
    assert_true(clipped < full && clipped > 100 * 40);
    /* every tooth (odd i, y = 60 between neighbours at 40) loses its tip above y = 50: a
     * triangle 10 high on a base of dx (half the rise); the last tooth stands on the right
     * side x = 100 and loses half a tip */
    double dx = 100.0 / (Z - 1);
    double tips = (Z / 2 - 1) * 0.5 * dx * 10 + 0.5 * (dx / 2) * 10;
    assert_float_equal(clipped, full - tips, 1e-6);
    /* entirely outside: nothing */
    const double off[6] = {-30, -30, -10, -30, -20, -5};
    n = 3;
    memcpy(buf, off, sizeof off);
    assert_true(fr_clip_polygon(LIM, &buf, &cap, &spare, &cap_spare, &n));
    assert_int_equal(n, 0);
    free(buf);
    free(spare);
}

static fr_draw_cmd stroke(const float *xy, size_t n)
{
    fr_draw_cmd c;
    memset(&c, 0, sizeof c);
    c.kind = FR_DRAW_STROKE;
    c.xy_px = xy;
    c.n_points = n;
    c.stroke.width_px = 1;
    c.stroke.color = (fr_rgba){0, 0, 0, 255};
    return c;
}

static void stroke_pieces(void **state)
{
    (void)state;
    const float xy[] = {1, 1, 1, 1, 5, 1, NAN, 0, 7, 7, 9, 9, INFINITY, 3};
    fr_draw_cmd c = stroke(xy, 7);
    fr_stroke_shape sh = fr_stroke_shape_of(&c.stroke);
    double pts[14];
    bool closed;
    size_t i = 0;
    /* repeats dropped, non-finite points break */
    assert_int_equal(fr_stroke_next_piece(&c, &sh, &i, pts, &closed), 2);
    assert_true(pts[0] == 1 && pts[2] == 5 && !closed);
    assert_int_equal(fr_stroke_next_piece(&c, &sh, &i, pts, &closed), 2);
    assert_true(pts[0] == 7 && pts[3] == 9);
    assert_int_equal(i, 7);
    /* closed: only with every point finite; a repeated first point at the end is dropped */
    const float sq[] = {0, 0, 4, 0, 4, 4, 0, 4, 0, 0};
    c = stroke(sq, 5);
    c.stroke.closed = true;
    i = 0;
    assert_int_equal(fr_stroke_next_piece(&c, &sh, &i, pts, &closed), 4);
    assert_true(closed);
    c = stroke(xy, 7);
    c.stroke.closed = true;
    i = 0;
    fr_stroke_next_piece(&c, &sh, &i, pts, &closed);
    assert_false(closed);
    /* snapping: width 3 is odd (pixel centres), 2 even (edges); square ends by the half width */
    const float ln[] = {10.2f, 20.7f, 30.9f, 20.7f};
    c = stroke(ln, 2);
    c.stroke.snap = true;
    c.stroke.width_px = 2.6f;
    sh = fr_stroke_shape_of(&c.stroke);
    assert_true(sh.width_px == 3 && sh.odd);
    i = 0;
    assert_int_equal(fr_stroke_next_piece(&c, &sh, &i, pts, &closed), 2);
    assert_true(pts[0] == 10.5 && pts[1] == 20.5 && pts[2] == 30.5);
    fr_stroke_square_ends(pts, 2, 1.5);
    assert_true(pts[0] == 9 && pts[2] == 32);
    c.stroke.width_px = 2.2f;
    sh = fr_stroke_shape_of(&c.stroke);
    assert_true(sh.width_px == 2 && !sh.odd);
    assert_true(fr_snap_coord(20.7, false) == 21);
}

static void dash_rules(void **state)
{
    (void)state;
    fr_stroke_style st = {.width_px = 1, .color = {0, 0, 0, 255}, .n_dash = 2,
                          .dash_px = {6, -2}};
    fr_stroke_shape sh = fr_stroke_shape_of(&st);
    assert_int_equal(sh.n_dash, 2);
    assert_true(sh.dash_px[1] == 0 && sh.period_px == 6 && !sh.invisible);
    st.dash_px[0] = 0.4f, st.dash_px[1] = 0.4f; /* shorter than a pixel: solid */
    sh = fr_stroke_shape_of(&st);
    assert_int_equal(sh.n_dash, 0);
    assert_false(sh.invisible);
    st.dash_px[0] = 0, st.dash_px[1] = 4; /* never on */
    assert_true(fr_stroke_shape_of(&st).invisible);
    st.n_dash = 0;
    st.color.a = 0;
    assert_true(fr_stroke_shape_of(&st).invisible);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(segments),
        cmocka_unit_test(polygons),
        cmocka_unit_test(stroke_pieces),
        cmocka_unit_test(dash_rules),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
