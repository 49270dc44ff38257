/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Figures `elevation` (slide 102: the car in side view with its special points) and
 * `pitch-node` (slide 104: vertical amplitude along the body in each mode). */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "fig_common.h"
#include "fig_pitch.h"

static const fr_rgba k_ink = { 40, 40, 40, 255 };
static const fr_rgba k_body = { 226, 233, 241, 255 };
static const fr_rgba k_white = { 255, 255, 255, 255 };
static const fr_rgba k_blue = { 0, 114, 178, 255 };
static const fr_rgba k_red = { 213, 94, 0, 255 };
static const fr_rgba k_green = { 0, 158, 115, 255 };
static const fr_rgba k_purple = { 204, 121, 167, 255 };
static const fr_rgba k_grey = { 120, 120, 120, 255 };

/* Body side profile in display units, x behind the front axle, y above the ground. */
static size_t body_profile(const char *style, double l, double fo, double ro, double h_roof,
                           double h_bonnet, double gc, double *x, double *y)
{
    size_t n = 0;
#define P(px, py) (x[n] = (px), y[n] = (py), n++)
    if (strcmp(style, "sports") == 0) {
        /* long bonnet with the wings swelling over the wheels, a rounded cabin set back
         * towards the rear axle, a sloping tail (an XK150 coupe outline) */
        P(-fo + 0.03 * l, gc + 0.04 * h_bonnet);
        P(-fo, 0.30 * h_bonnet);
        P(-fo - 0.01 * l, 0.50 * h_bonnet);
        P(-fo + 0.01 * l, 0.64 * h_bonnet);
        P(-fo + 0.05 * l, 0.75 * h_bonnet);
        P(-0.12 * l, 0.85 * h_bonnet);
        P(-0.03 * l, 0.92 * h_bonnet);
        P(0.08 * l, 0.94 * h_bonnet);
        P(0.22 * l, 0.95 * h_bonnet);
        P(0.40 * l, 0.97 * h_bonnet);
        P(0.54 * l, h_bonnet);
        P(0.60 * l, 0.84 * h_roof + 0.16 * h_bonnet);
        P(0.65 * l, 0.96 * h_roof);
        P(0.71 * l, h_roof);
        P(0.79 * l, 0.99 * h_roof);
        P(0.87 * l, 0.94 * h_roof);
        P(0.95 * l, 0.85 * h_roof);
        P(1.03 * l, 0.16 * h_roof + 0.86 * h_bonnet);
        P(l + 0.30 * ro, 0.97 * h_bonnet);
        P(l + 0.60 * ro, 0.90 * h_bonnet);
        P(l + 0.85 * ro, 0.76 * h_bonnet);
        P(l + 0.98 * ro, 0.58 * h_bonnet);
        P(l + ro, 0.40 * h_bonnet);
        P(l + 0.96 * ro, gc + 0.08 * h_bonnet);
        P(l + 0.80 * ro, gc);
    } else if (strcmp(style, "hatchback") == 0) {
        P(-fo, gc + 0.1 * h_bonnet);
        P(-fo, 0.85 * h_bonnet);
        P(0.15 * l, h_bonnet);
        P(0.30 * l, 1.03 * h_bonnet);
        P(0.55 * l, h_roof);
        P(l + 0.5 * ro, 0.98 * h_roof);
        P(l + ro, 0.75 * h_roof);
        P(l + ro, gc + 0.1 * h_bonnet);
        P(l + 0.8 * ro, gc);
        P(-fo + 0.2 * fo, gc);
    } else { /* saloon / generic: three boxes */
        P(-fo, gc + 0.1 * h_bonnet);
        P(-fo, 0.85 * h_bonnet);
        P(-0.5 * fo, h_bonnet);
        P(0.25 * l, 1.02 * h_bonnet);
        P(0.42 * l, h_roof);
        P(0.85 * l, h_roof);
        P(1.02 * l, 1.05 * h_bonnet);
        P(l + ro, h_bonnet);
        P(l + ro, gc + 0.1 * h_bonnet);
        P(l + 0.8 * ro, gc);
        P(-fo + 0.2 * fo, gc);
    }
#undef P
    return n;
}

/* The c.g. symbol: a circle with two opposite quadrants filled. */
static void cg_symbol(fr_panel *p, double cx, double cy, double r)
{
    fr_shape_style circ = { .fill = k_white, .stroke = k_ink, .width_lpx = 2 };
    fr_panel_add_circle(p, cx, cy, r, &circ);
    fr_shape_style q = { .fill = k_ink, .line = FR_LINE_NONE };
    for (int k = 0; k < 2; k++) {
        double xs[12], ys[12];
        xs[0] = cx;
        ys[0] = cy;
        double a0 = k == 0 ? 0.0 : M_PI;
        for (int i = 0; i <= 9; i++) {
            double a = a0 + (M_PI / 2) * i / 9.0;
            xs[i + 1] = cx + r * cos(a);
            ys[i + 1] = cy + r * sin(a);
        }
        fr_panel_add_polygon(p, xs, ys, 11, &q);
    }
}

static void text(fr_panel *p, const char *s, double x, double y, int anchor, fr_rgba color,
                 bool bold)
{
    fr_annotation a = { .text = s, .x = x, .y = y, .anchor = anchor, .color = color, .bold = bold };
    fr_panel_add_text(p, &a);
}

static void arrow_text(fr_panel *p, const char *s, double x, double y, int anchor, double tx,
                       double ty, fr_rgba color)
{
    fr_annotation a = { .text = s, .x = x, .y = y, .anchor = anchor, .arrow = true,
                        .arrow_x = tx, .arrow_y = ty, .color = color };
    fr_panel_add_text(p, &a);
}

/* Geometry the side elevation can draw: wheels (arches 1.12 x the radius) apart from each
 * other and lower than the body, the bonnet between the sill and the roof, the c.g. inside the
 * body's height. Anything else is refused naming the keys instead of drawing overlapping
 * wheels over the title. */
static fr_status elevation_geometry_check(const fr_vehicle *v, const fr_geometry *g,
                                          double wheelbase_m, fr_error *err)
{
    char a[48], b[48];
    const double arch = 1.12 * g->wheel_radius_m;
    if (!(2.0 * arch < wheelbase_m)) {
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->wheel_radius_m, 4, a, sizeof a);
        fr_vehicle_format_si(v, FR_KIND_LENGTH, wheelbase_m, 4, b, sizeof b);
        return fr_error_set(err, FR_ERR_INPUT,
                            "geometry.wheel_radius = %s is too large for "
                            "body.wheelbase = %s: the wheels and their arches would overlap "
                            "(the radius must be below wheelbase / 2.24)",
                            a, b);
    }
    if (!(2.0 * arch < g->body_height_m)) {
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->wheel_radius_m, 4, a, sizeof a);
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->body_height_m, 4, b, sizeof b);
        return fr_error_set(err, FR_ERR_INPUT,
                            "geometry.wheel_radius = %s is too large for "
                            "geometry.body_height = %s: the wheels would stand above the roof "
                            "(the radius must be below body_height / 2.24)",
                            a, b);
    }
    if (!(g->ground_clearance_m < g->bonnet_height_m && g->bonnet_height_m <= g->body_height_m)) {
        char c[48];
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->ground_clearance_m, 4, a, sizeof a);
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->bonnet_height_m, 4, b, sizeof b);
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->body_height_m, 4, c, sizeof c);
        return fr_error_set(err, FR_ERR_INPUT,
                            "the side elevation needs geometry.ground_clearance (%s) < bonnet_height (%s) "
                            "<= body_height (%s)",
                            a, b, c);
    }
    if (!(g->cg_height_m < g->body_height_m)) {
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->cg_height_m, 4, a, sizeof a);
        fr_vehicle_format_si(v, FR_KIND_LENGTH, g->body_height_m, 4, b, sizeof b);
        return fr_error_set(err, FR_ERR_INPUT,
                            "body.cg_height = %s is above geometry.body_height = %s",
                            a, b);
    }
    return FR_OK;
}

fr_status fp_applies_elevation(const fr_vehicle *v, fr_error *err)
{
    fr_pitch_plane pp;
    fr_pitch_result r;
    fr_status st = fp_pitch(v, &pp, &r, err);
    if (st != FR_OK)
        return st;
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    return elevation_geometry_check(v, &g, r.wheelbase_m, err);
}

FP_BUILD(fp_build_elevation)
{
    const bool compact = fr_fig_compact(req);
    const fr_vehicle *v = req->vehicle;
    fr_pitch_plane pp;
    fr_pitch_result r;
    fr_status st = fp_pitch(v, &pp, &r, err);
    if (st != FR_OK)
        return st;
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    if ((st = elevation_geometry_check(v, &g, r.wheelbase_m, err)) != FR_OK)
        return st;
    fp_len L = fp_len_of(v);
    const double u = L.factor;
    const double l = r.wheelbase_m / u, lf = pp.cg_to_front_m / u;
    const double fo = g.front_overhang_m / u, ro = g.rear_overhang_m / u;
    const double R = g.wheel_radius_m / u, hcg = g.cg_height_m / u;
    const double hroof = g.body_height_m / u, hb = g.bonnet_height_m / u;
    const double gc = g.ground_clearance_m / u;
    const char *style = g.style ? g.style : "generic";
    const double car_len = l + fo + ro;

    /* special points, x behind the front axle (display units) */
    const fr_pitch_mode *pm = &r.modes[r.pitch_mode], *bm = &r.modes[r.bounce_mode];
    double x_cg = lf, x_sc = r.spring_centre_alpha_m / u;
    double x_pn = lf - pm->node_m / u, x_bn = lf - bm->node_m / u;
    double x_h = lf - r.percussion_h_m / u, x_j = lf + r.percussion_j_m / u;
    /* show points within 2 car lengths of the car on an extended ground line; farther ones as
     * an arrow with their distance */
    const double reach = 2.0 * car_len;
    double x_lo = -fo, x_hi = l + ro;
    const double pts[4] = { x_pn, x_bn, x_h, x_j };
    for (int i = 0; i < 4; i++) {
        if (!isfinite(pts[i]))
            continue;
        if (pts[i] < x_lo && pts[i] > -fo - reach)
            x_lo = pts[i];
        if (pts[i] > x_hi && pts[i] < l + ro + reach)
            x_hi = pts[i];
    }
    double pad = 0.06 * (x_hi - x_lo);
    double X0 = x_lo - pad, X1 = x_hi + pad;
    /* room beyond the car for the arrow to a point too far away to draw */
    for (int i = 0; i < 4; i++) {
        if (!isfinite(pts[i]) || pts[i] > l + ro + reach)
            X1 = fmax(X1, l + ro + 0.2 * car_len);
        if (isfinite(pts[i]) && pts[i] < -fo - reach)
            X0 = fmin(X0, -fo - 0.2 * car_len);
    }

    char title[200];
    snprintf(title, sizeof title, "%s: side elevation with c.g., spring centre, nodes and "
                                  "centres of percussion",
             fr_vehicle_title(v));
    fr_chart *c = fr_fig_chart(req, title, err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    double ylo = -0.62 * (X1 - X0) * 0.32, yhi = hroof + 0.16 * (X1 - X0);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .drawing = true,
        .x = { .min = X0, .max = X1, .hidden = true },
        .y = { .min = ylo, .max = yhi, .hidden = true },
        .legend = FR_LEGEND_NONE });

    /* ground: solid under the car, dashed where it is extended to reach far points */
    double gx[2] = { -fo - 0.02 * car_len, l + ro + 0.02 * car_len }, gy[2] = { 0, 0 };
    fr_series_style ground = { .color = k_ink, .width_lpx = 3 };
    fr_panel_add_line(p, NULL, gx, gy, 2, &ground);
    fr_series_style ext = { .color = k_grey, .width_lpx = 2, .line = FR_LINE_DASHED };
    if (X0 < gx[0]) {
        double ex[2] = { X0, gx[0] }, ey[2] = { 0, 0 };
        fr_panel_add_line(p, NULL, ex, ey, 2, &ext);
    }
    if (X1 > gx[1]) {
        double ex[2] = { gx[1], X1 }, ey[2] = { 0, 0 };
        fr_panel_add_line(p, NULL, ex, ey, 2, &ext);
        if (X1 - gx[1] > 0.3 * (X1 - X0))
            text(p, "extended ground line", X1 - 0.01 * (X1 - X0), 0.006 * (X1 - X0),
                 FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM, k_grey, false);
    }

    /* body and wheels */
    double bx[32], by[32];
    size_t nb = body_profile(style, l, fo, ro, hroof, hb, gc, bx, by);
    fr_shape_style body = { .fill = k_body, .stroke = k_ink, .width_lpx = 3 };
    fr_panel_add_polygon(p, bx, by, nb, &body);
    fr_shape_style arch = { .fill = k_white, .stroke = k_ink, .width_lpx = 2 };
    fr_shape_style tire = { .fill = { 70, 70, 70, 255 }, .stroke = k_ink, .width_lpx = 2 };
    fr_shape_style rim = { .fill = { 210, 210, 210, 255 }, .stroke = k_ink, .width_lpx = 2 };
    for (int w = 0; w < 2; w++) {
        double wx = w == 0 ? 0.0 : l;
        fr_panel_add_circle(p, wx, R, 1.12 * R, &arch);
        fr_panel_add_circle(p, wx, R, R, &tire);
        fr_panel_add_circle(p, wx, R, 0.58 * R, &rim);
        fr_panel_add_circle(p, wx, R, 0.08 * R, &(fr_shape_style){ .fill = k_ink, .stroke = k_ink });
        text(p, w == 0 ? "front axle" : "rear axle", wx, -0.006 * (X1 - X0),
             FR_ANCHOR_CENTER | FR_ANCHOR_TOP, k_ink, false);
    }

    /* the longitudinal axis through the c.g. on which the points lie */
    double ax[2] = { X0 + 0.5 * pad, X1 - 0.5 * pad }, ay[2] = { hcg, hcg };
    fr_panel_add_line(p, NULL, ax, ay, 2, &(fr_series_style){ .color = k_grey, .width_lpx = 1.5f,
                                                              .line = FR_LINE_DASH_DOT });
    cg_symbol(p, x_cg, hcg, 0.11 * R + 0.012 * car_len);
    text(p, "c.g.", x_cg + 0.035 * car_len, hcg - 0.035 * car_len, FR_ANCHOR_LEFT | FR_ANCHOR_TOP, k_ink, true);

    char buf[160], n1[32], n2[32];
    /* spring centre */
    fr_panel_add_point(p, x_sc, hcg, NULL, &(fr_series_style){ .color = k_green,
                                                               .marker = FR_MARKER_TRIANGLE,
                                                               .marker_size_px = 18 });
    /* compact: "SC" alone (the key line says what it is), clear of the front axle's label */
    arrow_text(p, compact ? "SC" : "spring centre SC", x_sc - 0.02 * car_len, -0.006 * (X1 - X0),
               FR_ANCHOR_RIGHT | FR_ANCHOR_TOP, x_sc, hcg - 0.01 * car_len, k_green);

    /* nodes and centres of percussion; a far point gets an arrow with its distance */
    struct {
        double x, y_label;
        const char *what;
        fr_rgba col;
        double dist;
    } mark[2] = {
        { x_pn, hroof + (compact ? 0.075 : 0.09) * (X1 - X0), NULL, k_blue, pm->node_m / u },
        { x_bn, hroof + (compact ? 0.035 : 0.04) * (X1 - X0), NULL, k_red, bm->node_m / u },
    };
    char lab0[160], lab1[160];
    if (pm->node_m == 0.0) /* uncoupled: pitch about the c.g. itself */
        snprintf(lab0, sizeof lab0, "pitch node at the c.g. = H (%s Hz)",
                 fr_fmt_fixed(pm->freq_hz, 3, n2, sizeof n2));
    else
        snprintf(lab0, sizeof lab0, "pitch node X = %s %s %s%s (%s Hz)",
                 fr_fmt_fixed(fabs(pm->node_m / u), 2, n1, sizeof n1), L.name,
                 pm->node_m >= 0 ? "ahead" : "behind", pm->node_m >= 0 ? " = H" : " = J",
                 fr_fmt_fixed(pm->freq_hz, 3, n2, sizeof n2));
    snprintf(lab1, sizeof lab1, "bounce node X = %s %s %s%s (%s Hz)",
             fr_fmt_fixed(fabs(bm->node_m / u), 2, n1, sizeof n1), L.name,
             bm->node_m >= 0 ? "ahead" : "behind", bm->node_m >= 0 ? " = H" : " = J",
             fr_fmt_fixed(bm->freq_hz, 3, n2, sizeof n2));
    if (r.nodes_at_axles) { /* DI = 1: each end on its own spring, its node on the other axle */
        const fr_pitch_mode *md[2] = { pm, bm };
        char *lab[2] = { lab0, lab1 };
        for (int i = 0; i < 2; i++)
            snprintf(lab[i], sizeof lab0, "node on the %s axle = %s (%s Hz: the %s end on its spring)",
                     md[i]->node_m > 0 ? "front" : "rear", md[i]->node_m > 0 ? "H" : "J",
                     fr_fmt_fixed(md[i]->freq_hz, 3, n2, sizeof n2),
                     md[i]->node_m > 0 ? "rear" : "front");
    }
    mark[0].what = lab0;
    mark[1].what = lab1;
    for (int i = 0; i < 2; i++) {
        double x = mark[i].x;
        if (isfinite(x) && x >= X0 && x <= X1) {
            fr_panel_add_circle(p, x, hcg, 0.011 * (X1 - X0),
                                &(fr_shape_style){ .fill = k_white, .stroke = mark[i].col, .width_lpx = 3 });
            fr_panel_add_point(p, x, hcg, NULL, &(fr_series_style){ .color = k_purple,
                                                                    .marker = FR_MARKER_CROSS,
                                                                    .marker_size_px = 18 });
            /* vertical leader to the label */
            double vx[2] = { x, x }, vy[2] = { hcg, mark[i].y_label - 0.01 * (X1 - X0) };
            fr_panel_add_line(p, NULL, vx, vy, 2, &(fr_series_style){ .color = mark[i].col,
                                                                      .width_lpx = 1.5f,
                                                                      .line = FR_LINE_DOTTED });
            int anchor = x > 0.5 * (X0 + X1) ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT;
            if (x > X0 + 0.35 * (X1 - X0) && x < X0 + 0.65 * (X1 - X0))
                anchor = FR_ANCHOR_CENTER;
            text(p, mark[i].what, x, mark[i].y_label, anchor | FR_ANCHOR_BOTTOM, mark[i].col, true);
        } else {
            /* off the drawing: arrow at the edge with the distance */
            int behind = !isfinite(x) ? 1 : x > X1;
            double ex = behind ? X1 - 0.02 * (X1 - X0) : X0 + 0.02 * (X1 - X0);
            if (isfinite(mark[i].dist))
                snprintf(buf, sizeof buf, "%s", mark[i].what);
            else
                snprintf(buf, sizeof buf, "%s node at infinity (uncoupled)",
                         i == 0 ? "pitch" : "bounce");
            /* the label at the top corner, the arrow down to the axis beyond the car */
            fr_annotation a = { .text = buf, .x = behind ? X1 - 0.005 * (X1 - X0) : X0 + 0.005 * (X1 - X0),
                                .y = mark[i].y_label,
                                .anchor = (behind ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT) | FR_ANCHOR_BOTTOM,
                                .arrow = true, .arrow_x = ex, .arrow_y = hcg, .color = mark[i].col,
                                .bold = true };
            fr_panel_add_text(p, &a);
        }
    }
    char key[160];
    if (compact)
        snprintf(key, sizeof key, "\xe2\x97\x8b node   \xc3\x97 centre of percussion   SC spring centre   (%s)",
                 L.name);
    else if (r.modes_degenerate)
        snprintf(key, sizeof key, "%s", "\xe2\x97\x8b node   \xc3\x97 centre of percussion   (degenerate: one repeated frequency, every point is a node of some mode)");
    else
        snprintf(key, sizeof key, "%s", "\xe2\x97\x8b node   \xc3\x97 centre of percussion (H ahead, J behind: H, J coincide with the nodes)");
    text(p, key,
         X0 + 0.01 * (X1 - X0), yhi - 0.01 * (X1 - X0), FR_ANCHOR_LEFT | FR_ANCHOR_TOP, k_grey, false);

    /* dimensions below the ground, one row each */
    double row = 0.045 * (X1 - X0), y0 = -0.02 * (X1 - X0);
    fr_shape_style dim = { .stroke = k_ink, .width_lpx = 1.5f };
    /* compact: the unit once in the key line instead of in every dimension label */
    char unit[16];
    snprintf(unit, sizeof unit, "%s%s", compact ? "" : " ", compact ? "" : L.name);
#define DIM(xa, xb, k, fmt, val)                                                               \
    do {                                                                                       \
        snprintf(buf, sizeof buf, fmt, fr_fmt_fixed(val, 2, n1, sizeof n1), unit);                 \
        fr_panel_add_dimension(p, xa, y0, xb, y0, -(k)*row, buf, &dim);                       \
    } while (0)
    DIM(0.0, x_cg, 1, "lf = %s%s", lf);
    DIM(x_cg, l, 1, "lr = %s%s", l - lf);
    DIM(0.0, x_sc, 2, "\xce\xb1 = %s%s", x_sc);
    DIM(x_sc, l, 2, "\xce\xb2 = %s%s", l - x_sc);
    if (isfinite(x_h) && x_h >= X0) {
        snprintf(buf, sizeof buf, "r = %s%s", fr_fmt_fixed(r.percussion_h_m / u, 2, n1, sizeof n1),
                 unit);
        double xa = fmin(x_h, x_cg), xb = fmax(x_h, x_cg);
        if (r.percussion_h_m == 0.0) { /* uncoupled: H is the c.g., a dimension of no length */
            snprintf(buf, sizeof buf, compact ? "r = 0 (H at c.g.)" : "r = 0: H is the c.g.");
            text(p, buf, x_cg - 0.01 * (X1 - X0), y0 - 3 * row,
                 FR_ANCHOR_RIGHT | (compact ? FR_ANCHOR_TOP : FR_ANCHOR_MIDDLE), k_ink, false);
        } else if (xb - xa > 0.15 * (X1 - X0)) {
            fr_panel_add_dimension(p, xa, y0, xb, y0, -3 * row, buf, &dim);
        } else { /* too short for its label: the label beside it */
            fr_panel_add_dimension(p, xa, y0, xb, y0, -3 * row, NULL, &dim);
            /* compact: below its line like the dimension labels, clear of the row above */
            text(p, buf, xa - 0.01 * (X1 - X0), y0 - 3 * row,
                 FR_ANCHOR_RIGHT | (compact ? FR_ANCHOR_TOP : FR_ANCHOR_MIDDLE), k_ink, false);
        }
    } else {
        snprintf(buf, sizeof buf, compact ? "r = %s%s (H beyond)" : "r = %s %s (H beyond the drawing)",
                 fr_fmt_fixed(r.percussion_h_m / u, 2, n1, sizeof n1), compact ? "" : L.name);
        arrow_text(p, buf, x_cg - 0.05 * (X1 - X0), y0 - 3 * row,
                   FR_ANCHOR_RIGHT | (compact ? FR_ANCHOR_TOP : FR_ANCHOR_MIDDLE),
                   X0 + 0.01 * (X1 - X0), y0 - 3 * row, k_ink);
    }
    if (isfinite(x_j) && x_j <= X1) {
        snprintf(buf, sizeof buf, "s = %s%s", fr_fmt_fixed(r.percussion_j_m / u, 2, n1, sizeof n1), unit);
        if (x_j - x_cg > 0.15 * (X1 - X0)) {
            fr_panel_add_dimension(p, x_cg, y0, x_j, y0, -4 * row, buf, &dim);
        } else {
            fr_panel_add_dimension(p, x_cg, y0, x_j, y0, -4 * row, NULL, &dim);
            text(p, buf, x_j + 0.01 * (X1 - X0), y0 - 4 * row,
                 FR_ANCHOR_LEFT | (compact ? FR_ANCHOR_TOP : FR_ANCHOR_MIDDLE), k_ink, false);
        }
    } else {
        if (isfinite(r.percussion_j_m))
            snprintf(buf, sizeof buf,
                     compact ? "s = %s%s (J beyond)" : "s = %s %s (J beyond the drawing)",
                     fr_fmt_fixed(r.percussion_j_m / u, 2, n1, sizeof n1), compact ? "" : L.name);
        else
            snprintf(buf, sizeof buf, "%s",
                     compact ? "J at infinity" : "J at infinity (uncoupled: e = 0)");
        arrow_text(p, buf, x_cg + 0.05 * (X1 - X0), y0 - 4 * row,
                   FR_ANCHOR_LEFT | (compact ? FR_ANCHOR_TOP : FR_ANCHOR_MIDDLE),
                   X1 - 0.01 * (X1 - X0), y0 - 4 * row, k_ink);
    }
#undef DIM

    /* data: the points in SI, and the drawing scale */
    fr_dataset_add_scalar(data, "wheelbase_m", r.wheelbase_m, "m", NULL);
    fr_dataset_add_scalar(data, "cg_to_front_m", pp.cg_to_front_m, "m", NULL);
    fr_dataset_add_scalar(data, "cg_height_m", g.cg_height_m, "m", NULL);
    fr_dataset_add_scalar(data, "spring_centre_from_front_m", r.spring_centre_alpha_m, "m", NULL);
    fr_dataset_add_scalar(data, "spring_centre_from_rear_m", r.spring_centre_beta_m, "m", NULL);
    fr_dataset_add_scalar(data, "node_pitch_m", pm->node_m, "m", "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, "node_bounce_m", bm->node_m, "m", "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, "percussion_h_m", r.percussion_h_m, "m", "ahead of the c.g.");
    fr_dataset_add_scalar(data, "percussion_j_m", r.percussion_j_m, "m", "behind the c.g.");
    fr_dataset_add_scalar(data, "pitch_freq_hz", r.pitch_freq_hz, "Hz", NULL);
    fr_dataset_add_scalar(data, "bounce_freq_hz", r.bounce_freq_hz, "Hz", NULL);
    fr_dataset_add_scalar(data, "front_overhang_m", g.front_overhang_m, "m", NULL);
    fr_dataset_add_scalar(data, "rear_overhang_m", g.rear_overhang_m, "m", NULL);
    fr_dataset_add_note(data, "body_style", style);
    return fr_fig_finish(c, data, chart_out, err);
}

FP_BUILD(fp_build_pitch_node)
{
    const bool compact = fr_fig_compact(req);
    const fr_vehicle *v = req->vehicle;
    fr_pitch_plane pp;
    fr_pitch_result r;
    fr_status st = fp_pitch(v, &pp, &r, err);
    if (st != FR_OK)
        return st;
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    fp_len L = fp_len_of(v);
    const double u = L.factor;
    const double l = r.wheelbase_m / u, lf = pp.cg_to_front_m / u;
    const double fo = g.front_overhang_m / u, ro = g.rear_overhang_m / u;
    char title[200];
    snprintf(title, sizeof title, "%s: signed vertical displacement along the body in each principal mode",
             fr_vehicle_title(v));
    fr_chart *c = fr_fig_chart(req, title, err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    char xl[64];
    snprintf(xl, sizeof xl, "Distance behind the front axle (%s)", L.name);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .x = { .label = xl, .min = -fo, .max = l + ro },
        .y = { .label = "Relative displacement (each mode: largest on the body = +1)",
               .min = -1.1, .max = 1.1 },
        .legend = compact ? FR_LEGEND_AUTO : FR_LEGEND_BOTTOM_RIGHT });
    enum { N = 201 };
    double xs[N], amp[2][N];
    /* the signed shape: a pitch mode's ends move in opposite directions */
    for (int i = 0; i < N; i++)
        xs[i] = -fo + (l + ro + fo) * i / (N - 1);
    for (int m = 0; m < 2; m++) {
        const fr_pitch_mode *md = &r.modes[m];
        fp_mode_shape(md->shape_z_m, md->shape_theta_rad, lf, u, xs, N, amp[m]);
        char lab[128], n1[32], n2[32], where[64];
        if (isinf(md->node_m))
            snprintf(where, sizeof where, "no node: pure bounce");
        else if (md->node_m == 0.0)
            snprintf(where, sizeof where, "node at the c.g.");
        else
            snprintf(where, sizeof where, "node %s %s %s",
                     fr_fmt_fixed(fabs(md->node_m / u), 2, n2, sizeof n2), L.name,
                     md->node_m >= 0 ? "ahead of c.g." : "behind c.g.");
        snprintf(lab, sizeof lab, "%s mode, %s Hz (%s%s)",
                 md->kind == FR_MODE_PITCH ? "pitch" : "bounce",
                 fr_fmt_fixed(md->freq_hz, 3, n1, sizeof n1), where,
                 r.modes_degenerate ? "; repeated frequency" : "");
        /* compact: a legend narrow enough to stay clear of the seat values (nodes in data) */
        char short_lab[64];
        snprintf(short_lab, sizeof short_lab, "%s mode, %s Hz",
                 md->kind == FR_MODE_PITCH ? "pitch" : "bounce", n1);
        fr_panel_add_line(p, compact ? short_lab : lab, xs, amp[m], N,
                          &(fr_series_style){ .color = md->kind == FR_MODE_PITCH ? k_blue : k_red });
        fr_dataset_add_series(data, lab, "distance_behind_front_axle", "m", xs, "relative_amplitude",
                              "1", amp[m], N);
    }
    fr_panel_add_vline(p, 0.0, "front axle", &(fr_series_style){ .color = k_grey, .line = FR_LINE_DASHED });
    fr_panel_add_vline(p, l, "rear axle", &(fr_series_style){ .color = k_grey, .line = FR_LINE_DASHED });
    fr_panel_add_vline(p, lf, "c.g.", &(fr_series_style){ .color = k_ink, .line = FR_LINE_DOTTED });
    const double seats[2] = { g.seat_front_m, g.seat_rear_m };
    const char *seat_names[2] = { "front seat", "rear seat" };
    for (int s = 0; s < 2; s++) {
        if (!isfinite(seats[s]))
            continue;
        double xs_d = seats[s] / u;
        /* compact: the seats are too close together for two labels; one says "seats" */
        const char *seat_label = !compact ? seat_names[s] : s == 0 || !isfinite(seats[0]) ? "seats" : NULL;
        fr_panel_add_vline(p, xs_d, seat_label,
                           &(fr_series_style){ .color = k_green, .line = FR_LINE_DASH_DOT });
        for (int m = 0; m < 2; m++) {
            const fr_pitch_mode *md = &r.modes[m];
            /* interpolate the amplitude at the seat */
            double t = (xs_d + fo) / (l + ro + fo) * (N - 1);
            int i = (int)floor(t);
            if (i < 0 || i >= N - 1)
                continue;
            double a = amp[m][i] + (amp[m][i + 1] - amp[m][i]) * (t - i);
            char key[64];
            snprintf(key, sizeof key, "%s_%s_amplitude", s == 0 ? "seat_front" : "seat_rear",
                     md->kind == FR_MODE_PITCH ? "pitch" : "bounce");
            fr_dataset_add_scalar(data, key, a, "1", "relative to the mode's largest body amplitude");
            char lab[48], nb[32];
            snprintf(lab, sizeof lab, "%s", fr_fmt_fixed(a, 2, nb, sizeof nb));
            fr_panel_add_point(p, xs_d, a, lab,
                               &(fr_series_style){ .color = md->kind == FR_MODE_PITCH ? k_blue : k_red,
                                                   .marker = FR_MARKER_CIRCLE, .marker_size_px = 12 });
        }
    }
    fr_dataset_add_scalar(data, "node_pitch_m", r.modes[r.pitch_mode].node_m, "m", NULL);
    fr_dataset_add_scalar(data, "node_bounce_m", r.modes[r.bounce_mode].node_m, "m", NULL);
    return fr_fig_finish(c, data, chart_out, err);
}
