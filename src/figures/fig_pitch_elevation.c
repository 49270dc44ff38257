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
static const fr_rgba k_grey = { 120, 120, 120, 255 };
static const fr_rgba k_note = { 80, 80, 80, 255 }; /* grey text, still dark enough to read */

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

/* Text at (x, y) that the chart may move around that point (or shorten, or leave out). */
static void text(fr_panel *p, const char *s, const char *short_s, double x, double y, int anchor,
                 fr_rgba color, bool bold, int priority)
{
    fr_annotation a = { .text = s, .short_text = short_s, .x = x, .y = y, .anchor = anchor,
                        .color = color, .bold = bold, .priority = priority };
    fr_panel_add_text(p, &a);
}

static void arrow_text(fr_panel *p, const char *s, const char *short_s, double x, double y,
                       int anchor, double tx, double ty, fr_rgba color, int priority)
{
    fr_annotation a = { .text = s, .short_text = short_s, .x = x, .y = y, .anchor = anchor,
                        .arrow = true, .arrow_x = tx, .arrow_y = ty, .color = color,
                        .priority = priority };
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

/* The drawing in display units: x behind the front axle, y above the ground. */
typedef struct elev {
    fp_len L;
    double u;                         /* metres per display unit */
    double l, lf, fo, ro, R, hcg, hroof, hb, gc, car_len;
    double x_cg, x_sc, x_pn, x_bn, x_h, x_j;
    double X0, X1, ylo, yhi, span;    /* the drawing's range; span = X1 - X0 */
    const char *style;
} elev;

static void elev_frame(const fr_pitch_plane *pp, const fr_pitch_result *r, const fr_geometry *g,
                       fp_len L, elev *e)
{
    e->L = L;
    e->u = L.factor;
    const double u = e->u;
    e->l = r->wheelbase_m / u, e->lf = pp->cg_to_front_m / u;
    e->fo = g->front_overhang_m / u, e->ro = g->rear_overhang_m / u;
    e->R = g->wheel_radius_m / u, e->hcg = g->cg_height_m / u;
    e->hroof = g->body_height_m / u, e->hb = g->bonnet_height_m / u;
    e->gc = g->ground_clearance_m / u;
    e->style = g->style ? g->style : "generic";
    e->car_len = e->l + e->fo + e->ro;
    const fr_pitch_mode *pm = &r->modes[r->pitch_mode], *bm = &r->modes[r->bounce_mode];
    e->x_cg = e->lf, e->x_sc = r->spring_centre_alpha_m / u;
    e->x_pn = e->lf - pm->node_m / u, e->x_bn = e->lf - bm->node_m / u;
    e->x_h = e->lf - r->percussion_h_m / u, e->x_j = e->lf + r->percussion_j_m / u;
    /* show points within 2 car lengths of the car on an extended ground line; farther ones as
     * an arrow with their distance */
    const double reach = 2.0 * e->car_len;
    double x_lo = -e->fo, x_hi = e->l + e->ro;
    const double pts[4] = { e->x_pn, e->x_bn, e->x_h, e->x_j };
    for (int i = 0; i < 4; i++) {
        if (!isfinite(pts[i]))
            continue;
        if (pts[i] < x_lo && pts[i] > -e->fo - reach)
            x_lo = pts[i];
        if (pts[i] > x_hi && pts[i] < e->l + e->ro + reach)
            x_hi = pts[i];
    }
    double pad = 0.06 * (x_hi - x_lo);
    e->X0 = x_lo - pad, e->X1 = x_hi + pad;
    /* room beyond the car for the arrow to a point too far away to draw */
    for (int i = 0; i < 4; i++) {
        if (!isfinite(pts[i]) || pts[i] > e->l + e->ro + reach)
            e->X1 = fmax(e->X1, e->l + e->ro + 0.2 * e->car_len);
        if (isfinite(pts[i]) && pts[i] < -e->fo - reach)
            e->X0 = fmin(e->X0, -e->fo - 0.2 * e->car_len);
    }
    e->span = e->X1 - e->X0;
    e->ylo = -0.62 * e->span * 0.32, e->yhi = e->hroof + 0.16 * e->span;
}

/* Ground: solid under the car, dashed where it is extended to reach far points. */
static void elev_ground(fr_panel *p, const elev *e)
{
    double gx[2] = { -e->fo - 0.02 * e->car_len, e->l + e->ro + 0.02 * e->car_len }, gy[2] = { 0, 0 };
    fr_panel_add_line(p, NULL, gx, gy, 2, &(fr_series_style){ .color = k_ink, .width_lpx = 3 });
    fr_series_style ext = { .color = k_grey, .width_lpx = 2, .line = FR_LINE_DASHED };
    if (e->X0 < gx[0]) {
        double ex[2] = { e->X0, gx[0] }, ey[2] = { 0, 0 };
        fr_panel_add_line(p, NULL, ex, ey, 2, &ext);
    }
    if (e->X1 > gx[1]) {
        double ex[2] = { gx[1], e->X1 }, ey[2] = { 0, 0 };
        fr_panel_add_line(p, NULL, ex, ey, 2, &ext);
        if (e->X1 - gx[1] > 0.3 * e->span)
            text(p, "extended ground line", "ground", e->X1 - 0.01 * e->span, 0.006 * e->span,
                 FR_ANCHOR_RIGHT | FR_ANCHOR_BOTTOM, k_note, false, FR_PRIORITY_LOW);
    }
}

static void elev_body(fr_panel *p, const elev *e)
{
    double bx[32], by[32];
    size_t nb = body_profile(e->style, e->l, e->fo, e->ro, e->hroof, e->hb, e->gc, bx, by);
    fr_panel_add_polygon(p, bx, by, nb, &(fr_shape_style){ .fill = k_body, .stroke = k_ink, .width_lpx = 3 });
    fr_shape_style arch = { .fill = k_white, .stroke = k_ink, .width_lpx = 2 };
    fr_shape_style tire = { .fill = { 70, 70, 70, 255 }, .stroke = k_ink, .width_lpx = 2 };
    fr_shape_style rim = { .fill = { 210, 210, 210, 255 }, .stroke = k_ink, .width_lpx = 2 };
    for (int w = 0; w < 2; w++) {
        double wx = w == 0 ? 0.0 : e->l;
        fr_panel_add_circle(p, wx, e->R, 1.12 * e->R, &arch);
        fr_panel_add_circle(p, wx, e->R, e->R, &tire);
        fr_panel_add_circle(p, wx, e->R, 0.58 * e->R, &rim);
        fr_panel_add_circle(p, wx, e->R, 0.08 * e->R, &(fr_shape_style){ .fill = k_ink, .stroke = k_ink });
        text(p, w == 0 ? "front axle" : "rear axle", w == 0 ? "front" : "rear", wx,
             -0.006 * e->span, FR_ANCHOR_CENTER | FR_ANCHOR_TOP, k_ink, false, FR_PRIORITY_NORMAL);
    }
}

static double cg_radius(const elev *e)
{
    return 0.11 * e->R + 0.012 * e->car_len;
}

/* The longitudinal axis through the c.g. on which the points lie, and the c.g. itself (drawn
 * after the node markers, so that a node at the c.g. does not hide it). */
static void elev_axis(fr_panel *p, const elev *e)
{
    double ax[2] = { e->X0 + 0.03 * e->span, e->X1 - 0.03 * e->span }, ay[2] = { e->hcg, e->hcg };
    fr_panel_add_line(p, NULL, ax, ay, 2, &(fr_series_style){ .color = k_grey, .width_lpx = 1.5f,
                                                              .line = FR_LINE_DASH_DOT });
}

static void elev_cg(fr_panel *p, const elev *e)
{
    double rc = cg_radius(e);
    cg_symbol(p, e->x_cg, e->hcg, rc);
    fr_annotation a = { .text = "c.g.", .x = e->x_cg + 1.2 * rc, .y = e->hcg - 1.2 * rc,
                        .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_TOP, .color = k_ink, .bold = true,
                        .priority = FR_PRIORITY_HIGH, .placement = FR_PLACE_KEEP };
    fr_panel_add_text(p, &a);
}

/* The spring centre: a triangle just under the axis (clear of the c.g. symbol), named from
 * below the ground line with an arrow. */
static void elev_spring_centre(fr_panel *p, const elev *e)
{
    double y_mark = e->hcg - 1.9 * cg_radius(e);
    fr_panel_add_point(p, e->x_sc, y_mark, NULL, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_GREEN),
                                                                     .marker = FR_MARKER_TRIANGLE,
                                                                     .marker_size_px = 16 });
    arrow_text(p, "spring centre SC", "SC", e->x_sc - 0.02 * e->car_len, -0.006 * e->span,
               FR_ANCHOR_RIGHT | FR_ANCHOR_TOP, e->x_sc, y_mark - 0.012 * e->car_len, fr_chart_palette(FR_HUE_GREEN),
               FR_PRIORITY_NORMAL);
}

/* "pitch node X = 1.07 ft ahead = H (1.069 Hz)" and its short form. */
static void node_labels(const fr_pitch_result *r, const elev *e, char lab[2][160],
                        char shortlab[2][80])
{
    const fr_pitch_mode *md[2] = { &r->modes[r->pitch_mode], &r->modes[r->bounce_mode] };
    char n1[32], n2[32];
    for (int i = 0; i < 2; i++) {
        const fr_pitch_mode *m = md[i];
        const char *kind = fr_pitch_mode_kind_name(m->kind);
        fr_fmt_fixed(m->freq_hz, 3, n2, sizeof n2);
        snprintf(shortlab[i], 80, "%s node (%s Hz)", kind, n2);
        if (r->nodes_at_axles) /* DI = 1: each end on its own spring, its node on the other axle */
            snprintf(lab[i], 160, "node on the %s axle = %s (%s Hz: the %s end on its spring)",
                     m->node_m > 0 ? "front" : "rear", m->node_m > 0 ? "H" : "J", n2,
                     m->node_m > 0 ? "rear" : "front");
        else if (m->node_m == 0.0) /* uncoupled: pitch about the c.g. itself */
            snprintf(lab[i], 160, "%s node at the c.g. = H (%s Hz)", kind, n2);
        else if (!isfinite(m->node_m))
            snprintf(lab[i], 160, "%s node at infinity (uncoupled)", kind);
        else
            snprintf(lab[i], 160, "%s node X = %s %s %s%s (%s Hz)", kind,
                     fr_fmt_fixed(fabs(m->node_m / e->u), 2, n1, sizeof n1), e->L.name,
                     m->node_m >= 0 ? "ahead" : "behind", m->node_m >= 0 ? " = H" : " = J", n2);
    }
}

/* Nodes and centres of percussion on the axis, each with a leader up to its label; a point
 * off the drawing gets an arrow at the edge with its distance. */
/* The key line and the node labels under it: one column of text the chart sets line by line
 * from the top of the drawing. */
enum { TOP_STACK = 1 };

static void elev_nodes(fr_panel *p, const elev *e, const fr_pitch_result *r)
{
    char lab[2][160], shortlab[2][80];
    node_labels(r, e, lab, shortlab);
    const double xs[2] = { e->x_pn, e->x_bn }, y_top = e->yhi - 0.01 * e->span;
    const fr_rgba col[2] = { fr_chart_palette(FR_HUE_BLUE), fr_chart_palette(FR_HUE_VERMILLION) };
    for (int i = 0; i < 2; i++) {
        double x = xs[i];
        if (isfinite(x) && x >= e->X0 && x <= e->X1) {
            fr_panel_add_circle(p, x, e->hcg, 0.011 * e->span,
                                &(fr_shape_style){ .fill = k_white, .stroke = col[i], .width_lpx = 3 });
            fr_panel_add_point(p, x, e->hcg, NULL, &(fr_series_style){ .color = fr_chart_palette(FR_HUE_PURPLE),
                                                                       .marker = FR_MARKER_CROSS,
                                                                       .marker_size_px = 18 });
            int anchor = x > 0.5 * (e->X0 + e->X1) ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT;
            if (x > e->X0 + 0.35 * e->span && x < e->X0 + 0.65 * e->span)
                anchor = FR_ANCHOR_CENTER;
            /* a dotted leader down to the node's circle */
            fr_annotation a = { .text = lab[i], .short_text = shortlab[i], .x = x, .y = y_top,
                                .anchor = anchor | FR_ANCHOR_TOP, .color = col[i], .bold = true,
                                .arrow = true, .leader = true, .arrow_x = x,
                                .arrow_y = e->hcg + 0.011 * e->span,
                                .priority = FR_PRIORITY_HIGH, .placement = FR_PLACE_KEEP,
                                .stack = TOP_STACK };
            fr_panel_add_text(p, &a);
        } else {
            bool behind = !isfinite(x) || x > e->X1;
            double ex = behind ? e->X1 - 0.02 * e->span : e->X0 + 0.02 * e->span;
            fr_annotation a = { .text = lab[i], .short_text = shortlab[i],
                                .x = behind ? e->X1 - 0.005 * e->span : e->X0 + 0.005 * e->span,
                                .y = y_top,
                                .anchor = (behind ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT) | FR_ANCHOR_TOP,
                                .arrow = true, .arrow_x = ex, .arrow_y = e->hcg, .color = col[i],
                                .bold = true, .priority = FR_PRIORITY_HIGH, .placement = FR_PLACE_KEEP,
                                .stack = TOP_STACK };
            fr_panel_add_text(p, &a);
        }
    }
}

/* The key line at the top left: what the symbols mean. */
static void elev_key(fr_panel *p, const elev *e, const fr_pitch_result *r)
{
    char full[200], brief[120];
    snprintf(brief, sizeof brief, "\xe2\x97\x8b node   \xc3\x97 centre of percussion   SC spring centre   (%s)",
             e->L.name);
    if (r->modes_degenerate)
        snprintf(full, sizeof full, "%s", "\xe2\x97\x8b node   \xc3\x97 centre of percussion   (degenerate: one repeated frequency, every point is a node of some mode)");
    else
        snprintf(full, sizeof full, "%s", "\xe2\x97\x8b node   \xc3\x97 centre of percussion (H ahead, J behind: H, J coincide with the nodes)");
    fr_panel_add_text(p, &(fr_annotation){ .text = full, .short_text = brief,
                                           .x = e->X0 + 0.01 * e->span, .y = e->yhi - 0.01 * e->span,
                                           .anchor = FR_ANCHOR_LEFT | FR_ANCHOR_TOP, .color = k_note,
                                           .priority = FR_PRIORITY_HIGH, .stack = TOP_STACK });
}

/* A dimension labelled "name = value unit" (short form "name=value unit": tighter, with
 * its unit). */
static void dimension(fr_panel *p, const elev *e, double xa, double xb, double y0, double offset,
                      const char *name, double value)
{
    char full[80], brief[64], n1[32];
    fr_fmt_fixed(value, 2, n1, sizeof n1);
    snprintf(full, sizeof full, "%s = %s %s", name, n1, e->L.name);
    snprintf(brief, sizeof brief, "%s=%s %s", name, n1, e->L.name);
    fr_panel_add_dimension(p, xa, y0, xb, y0, offset, full,
                           &(fr_shape_style){ .stroke = k_ink, .width_lpx = 1.5f });
    fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief });
}

/* A distance from the c.g. to a centre of percussion (H ahead: side -1, J behind: +1), on its
 * own row: a dimension, or the label beside a short one, or an arrow when it is beyond the
 * drawing. */
static void percussion_row(fr_panel *p, const elev *e, double x_pt, double dist, int side,
                           double y0, double offset, const char *name, const char *letter)
{
    const double y_row = y0 + offset;
    char full[96], brief[64], n1[32];
    fr_fmt_fixed(dist / e->u, 2, n1, sizeof n1);
    bool drawable = isfinite(x_pt) && (side < 0 ? x_pt >= e->X0 : x_pt <= e->X1);
    int beside = (side < 0 ? FR_ANCHOR_RIGHT : FR_ANCHOR_LEFT) | FR_ANCHOR_MIDDLE;
    if (!drawable) {
        if (isfinite(dist)) {
            snprintf(full, sizeof full, "%s = %s %s (%s beyond the drawing)", name, n1, e->L.name, letter);
            snprintf(brief, sizeof brief, "%s = %s %s (%s beyond)", name, n1, e->L.name, letter);
        } else {
            snprintf(full, sizeof full, "%s at infinity (uncoupled: e = 0)", letter);
            snprintf(brief, sizeof brief, "%s at infinity", letter);
        }
        arrow_text(p, full, brief, e->x_cg + side * 0.05 * e->span, y_row, beside,
                   side < 0 ? e->X0 + 0.01 * e->span : e->X1 - 0.01 * e->span, y_row, k_ink,
                   FR_PRIORITY_NORMAL);
        return;
    }
    if (dist == 0.0) { /* uncoupled: H is the c.g., a dimension of no length */
        snprintf(full, sizeof full, "%s = 0: %s is the c.g.", name, letter);
        snprintf(brief, sizeof brief, "%s = 0 (%s at c.g.)", name, letter);
        text(p, full, brief, e->x_cg + side * 0.01 * e->span, y_row, beside, k_ink, false,
             FR_PRIORITY_NORMAL);
        return;
    }
    double xa = fmin(x_pt, e->x_cg), xb = fmax(x_pt, e->x_cg);
    if (xb - xa > 0.15 * e->span) {
        dimension(p, e, xa, xb, y0, offset, name, dist / e->u);
        return;
    }
    /* too short for its label: the label beside it */
    fr_panel_add_dimension(p, xa, y0, xb, y0, offset, NULL,
                           &(fr_shape_style){ .stroke = k_ink, .width_lpx = 1.5f });
    snprintf(full, sizeof full, "%s = %s %s", name, n1, e->L.name);
    snprintf(brief, sizeof brief, "%s=%s %s", name, n1, e->L.name);
    text(p, full, brief, side < 0 ? xa - 0.01 * e->span : xb + 0.01 * e->span, y_row, beside,
         k_ink, false, FR_PRIORITY_NORMAL);
}

/* Dimensions below the ground, one row each. */
static void elev_dimensions(fr_panel *p, const elev *e, const fr_pitch_result *r)
{
    double row = 0.045 * e->span, y0 = -0.02 * e->span;
    dimension(p, e, 0.0, e->x_cg, y0, -row, "lf", e->lf);
    dimension(p, e, e->x_cg, e->l, y0, -row, "lr", e->l - e->lf);
    dimension(p, e, 0.0, e->x_sc, y0, -2 * row, "\xce\xb1", e->x_sc);
    dimension(p, e, e->x_sc, e->l, y0, -2 * row, "\xce\xb2", e->l - e->x_sc);
    percussion_row(p, e, e->x_h, r->percussion_h_m, -1, y0, -3 * row, "r", "H");
    percussion_row(p, e, e->x_j, r->percussion_j_m, +1, y0, -4 * row, "s", "J");
}

static void elev_data(fr_dataset *data, const fr_pitch_plane *pp, const fr_pitch_result *r,
                      const fr_geometry *g, const char *style)
{
    const fr_pitch_mode *pm = &r->modes[r->pitch_mode], *bm = &r->modes[r->bounce_mode];
    fr_dataset_add_scalar(data, &FR_Q_wheelbase_m, r->wheelbase_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_cg_to_front_m, pp->cg_to_front_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_cg_height_m, g->cg_height_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_from_front_m, r->spring_centre_alpha_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_spring_centre_from_rear_m, r->spring_centre_beta_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_node_pitch_m, pm->node_m, "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_node_bounce_m, bm->node_m, "+ ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_percussion_h_m, r->percussion_h_m, "ahead of the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_percussion_j_m, r->percussion_j_m, "behind the c.g.");
    fr_dataset_add_scalar(data, &FR_Q_pitch_freq_hz, r->pitch_freq_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_bounce_freq_hz, r->bounce_freq_hz, NULL);
    fr_dataset_add_scalar(data, &FR_Q_front_overhang_m, g->front_overhang_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_rear_overhang_m, g->rear_overhang_m, NULL);
    fr_dataset_add_note(data, "body_style", style);
}

fr_status fp_build_elevation(const fr_figure_request *req, fr_chart **chart_out,
                             fr_dataset *data, fr_error *err)
{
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
    elev e;
    elev_frame(&pp, &r, &g, fp_len_of(v), &e);
    fr_chart *c = fr_fig_chart_titled(
        req, &(fr_title){.text = "side elevation with c.g., spring centre, nodes and centres of "
                                 "percussion",
                         .vehicle = fr_vehicle_title(v)},
        err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .drawing = true,
        .x = { .min = e.X0, .max = e.X1, .hidden = true },
        .y = { .min = e.ylo, .max = e.yhi, .hidden = true },
        .legend = FR_LEGEND_NONE });
    elev_ground(p, &e);
    elev_body(p, &e);
    elev_axis(p, &e);
    elev_spring_centre(p, &e);
    elev_key(p, &e, &r); /* the top of the column elev_nodes continues */
    elev_nodes(p, &e, &r);
    elev_cg(p, &e);
    elev_dimensions(p, &e, &r);
    elev_data(data, &pp, &r, &g, e.style);
    return fr_fig_finish(c, data, chart_out, err);
}

fr_status fp_build_pitch_node(const fr_figure_request *req, fr_chart **chart_out,
                              fr_dataset *data, fr_error *err)
{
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
    fr_chart *c = fr_fig_chart_titled(
        req, &(fr_title){.text = "signed vertical displacement along the body in each principal mode",
                         .vehicle = fr_vehicle_title(v)},
        err);
    if (!c)
        return err ? err->status : FR_ERR_NOMEM;
    char xl[64];
    snprintf(xl, sizeof xl, "Distance behind the front axle (%s)", L.name);
    fr_panel *p = fr_chart_add_panel(c, &(fr_panel_spec){
        .x = { .label = xl, .min = -fo, .max = l + ro },
        .y = { .label = "Relative displacement (each mode: largest on the body = +1)",
               .min = -1.1, .max = 1.1 },
        .legend = FR_LEGEND_BOTTOM_RIGHT });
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
                 fr_pitch_mode_kind_name(md->kind),
                 fr_fmt_fixed(md->freq_hz, 3, n1, sizeof n1), where,
                 r.modes_degenerate ? "; repeated frequency" : "");
        fr_panel_add_line(p, lab, xs, amp[m], N,
                          &(fr_series_style){ .color = m == r.pitch_mode ? fr_chart_palette(FR_HUE_BLUE) : fr_chart_palette(FR_HUE_VERMILLION) });
        char brief[80]; /* the node stays in the data */
        snprintf(brief, sizeof brief, "%s mode, %s Hz%s", fr_pitch_mode_kind_name(md->kind),
                 n1, r.modes_degenerate ? " (repeated frequency)" : "");
        fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = brief });
        fr_dataset_add_series(data, lab, &FR_Q_distance_behind_front_axle_m, xs, &FR_Q_relative_amplitude, amp[m], N);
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
        fr_panel_add_vline(p, xs_d, seat_names[s],
                           &(fr_series_style){ .color = fr_chart_palette(FR_HUE_GREEN), .line = FR_LINE_DASH_DOT });
        fr_panel_set_label_opts(p, &(fr_label_opts){ .short_text = "seat", .priority = FR_PRIORITY_LOW });
        for (int m = 0; m < 2; m++) {
            /* interpolate the amplitude at the seat */
            double t = (xs_d + fo) / (l + ro + fo) * (N - 1);
            int i = (int)floor(t);
            if (i < 0 || i >= N - 1)
                continue;
            double a = amp[m][i] + (amp[m][i + 1] - amp[m][i]) * (t - i);
            /* [seat][pitch mode?]: stable keys */
            static const fr_quantity *const seat_amplitude[2][2] = {
                {&FR_Q_seat_front_bounce_amplitude, &FR_Q_seat_front_pitch_amplitude},
                {&FR_Q_seat_rear_bounce_amplitude, &FR_Q_seat_rear_pitch_amplitude}};
            fr_dataset_add_scalar(data, seat_amplitude[s != 0][m == r.pitch_mode], a,
                                  "relative to the mode's largest body amplitude");
            char lab[48], nb[32];
            snprintf(lab, sizeof lab, "%s", fr_fmt_fixed(a, 2, nb, sizeof nb));
            fr_panel_add_point(p, xs_d, a, lab,
                               &(fr_series_style){ .color = m == r.pitch_mode ? fr_chart_palette(FR_HUE_BLUE) : fr_chart_palette(FR_HUE_VERMILLION),
                                                   .marker = FR_MARKER_CIRCLE, .marker_size_px = 12 });
        }
    }
    fr_dataset_add_scalar(data, &FR_Q_node_pitch_m, r.modes[r.pitch_mode].node_m, NULL);
    fr_dataset_add_scalar(data, &FR_Q_node_bounce_m, r.modes[r.bounce_mode].node_m, NULL);
    return fr_fig_finish(c, data, chart_out, err);
}
