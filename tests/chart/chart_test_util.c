/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "chart_test_util.h"
#include "flatride_config.h"

fr_fontset *test_fonts(void)
{
    fr_error err = {0};
    fr_fontset *fs = fr_fontset_load(FLATRIDE_STAGE_DATA_DIR "/fonts", &err);
    if (!fs)
        fail_msg("cannot load fonts: %s", err.message);
    return fs;
}

fr_rect_px test_text_box(const fr_fontset *fs, const fr_draw_cmd *cmd)
{
    fr_text_metrics m;
    fr_error err = {0};
    if (fr_text_measure(fs, cmd->text_style.font, cmd->text_style.size_px, cmd->text, &m, &err))
        fail_msg("measure: %s", err.message);
    float x = cmd->xy_px[0], y = cmd->xy_px[1];
    int h = cmd->text_style.anchor & FR_ANCHOR_HMASK, v = cmd->text_style.anchor & FR_ANCHOR_VMASK;
    /* Along the text (u) and across it (v, down = towards the descent), unrotated. */
    float u0 = h == FR_ANCHOR_CENTER ? -m.width_px / 2 : h == FR_ANCHOR_RIGHT ? -m.width_px : 0;
    float base = v == FR_ANCHOR_TOP      ? m.ascent_px
                 : v == FR_ANCHOR_MIDDLE ? (m.ascent_px - m.descent_px) / 2
                 : v == FR_ANCHOR_BOTTOM ? -m.descent_px
                                         : 0;
    float v0 = base - m.ascent_px, v1 = base + m.descent_px;
    float u1 = u0 + m.width_px;
    if (cmd->text_style.rotation_deg == 90) {
        /* Counter-clockwise: along-text goes up the image, "down" goes right. */
        return (fr_rect_px){x + v0, y - u1, x + v1, y - u0};
    }
    return (fr_rect_px){x + u0, y + v0, x + u1, y + v1};
}

size_t test_text_overlaps(const fr_fontset *fs, const fr_drawlist *dl, float slack_px)
{
    size_t n = fr_drawlist_count(dl), found = 0;
    for (size_t i = 0; i < n; i++) {
        fr_draw_cmd a = fr_drawlist_get(dl, i);
        if (a.kind != FR_DRAW_TEXT)
            continue;
        fr_rect_px ra = test_text_box(fs, &a);
        for (size_t j = i + 1; j < n; j++) {
            fr_draw_cmd b = fr_drawlist_get(dl, j);
            if (b.kind != FR_DRAW_TEXT)
                continue;
            fr_rect_px rb = test_text_box(fs, &b);
            float ox = fminf(ra.x1, rb.x1) - fmaxf(ra.x0, rb.x0);
            float oy = fminf(ra.y1, rb.y1) - fmaxf(ra.y0, rb.y0);
            if (ox > slack_px && oy > slack_px) {
                fprintf(stderr, "overlap: \"%s\" [%.1f %.1f %.1f %.1f] and \"%s\" [%.1f %.1f %.1f %.1f]\n",
                        a.text, ra.x0, ra.y0, ra.x1, ra.y1, b.text, rb.x0, rb.y0, rb.x1, rb.y1);
                found++;
            }
        }
    }
    return found;
}

fr_drawlist *test_emit(const fr_chart *c, const fr_fontset *fs)
{
    fr_error err = {0};
    fr_drawlist *dl = NULL;
    if (fr_chart_emit(c, fs, &dl, &err) != FR_OK)
        fail_msg("emit: %s", err.message);
    return dl;
}

void test_dump(const fr_drawlist *dl, FILE *f)
{
    fprintf(f, "I %d %d\n", fr_drawlist_width(dl), fr_drawlist_height(dl));
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.clipped)
            fprintf(f, "C %g %g %g %g\n", c.clip.x0, c.clip.y0, c.clip.x1, c.clip.y1);
        else
            fprintf(f, "C -\n");
        if (c.kind == FR_DRAW_TEXT) {
            fprintf(f, "T %g %d %d %d %d %d %d %g %g %s\n", c.text_style.size_px,
                    c.text_style.color.r, c.text_style.color.g, c.text_style.color.b,
                    (int)c.text_style.font, c.text_style.anchor, c.text_style.rotation_deg,
                    c.xy_px[0], c.xy_px[1], c.text);
            continue;
        }
        if (c.kind == FR_DRAW_STROKE)
            fprintf(f, "S %g %d %d %d %d %d %d %g %g", c.stroke.width_px, c.stroke.color.r,
                    c.stroke.color.g, c.stroke.color.b, c.stroke.color.a, (int)c.stroke.closed,
                    c.stroke.n_dash, c.stroke.dash_px[0], c.stroke.dash_px[1]);
        else
            fprintf(f, "F %d %d %d %d", c.fill.r, c.fill.g, c.fill.b, c.fill.a);
        fprintf(f, " %zu", c.n_points);
        for (size_t k = 0; k < c.n_points; k++)
            fprintf(f, " %.2f %.2f", c.xy_px[2 * k], c.xy_px[2 * k + 1]);
        fprintf(f, "\n");
    }
}

bool test_has_text(const fr_drawlist *dl, const char *s)
{
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && strcmp(c.text, s) == 0)
            return true;
    }
    return false;
}

/* Markers and arrowheads: small filled circles (24 points), squares and triangles, and the
 * two-stroke cross. Legend swatches count too (legend text sits beside them). */
static bool marker_box(const fr_draw_cmd *c, float max_px, fr_rect_px *box)
{
    size_t n = c->n_points;
    if (c->kind == FR_DRAW_FILL ? !(n == 24 || n == 3 || n == 4)
                                : !(c->kind == FR_DRAW_STROKE && n == 5 && isnan(c->xy_px[4])))
        return false;
    fr_rect_px r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (size_t k = 0; k < n; k++) {
        float x = c->xy_px[2 * k], y = c->xy_px[2 * k + 1];
        if (isnan(x))
            continue;
        r.x0 = fminf(r.x0, x), r.y0 = fminf(r.y0, y);
        r.x1 = fmaxf(r.x1, x), r.y1 = fmaxf(r.y1, y);
    }
    float w = r.x1 - r.x0, h = r.y1 - r.y0;
    if (!(w > 1 && h > 1 && w <= max_px && h <= max_px))
        return false;
    if (n == 4 && (fabsf(w - h) > 0.5f || c->xy_px[1] != c->xy_px[3]))
        return false; /* a rectangle (bar, swatch, legend box), not a square marker */
    *box = r;
    return true;
}

static bool boxes_overlap(fr_rect_px a, fr_rect_px b, float slack_px)
{
    float ox = fminf(a.x1, b.x1) - fmaxf(a.x0, b.x0);
    float oy = fminf(a.y1, b.y1) - fmaxf(a.y0, b.y0);
    return ox > slack_px && oy > slack_px;
}

test_layout_faults test_layout_check(const fr_fontset *fs, const fr_drawlist *dl, float slack_px,
                                     const char *what)
{
    test_layout_faults f = {0};
    size_t n = fr_drawlist_count(dl);
    float w = (float)fr_drawlist_width(dl), h = (float)fr_drawlist_height(dl);
    float max_marker = 0.03f * fminf(w, h) + 4;
    for (size_t i = 0; i < n; i++) {
        fr_draw_cmd a = fr_drawlist_get(dl, i);
        if (a.kind != FR_DRAW_TEXT)
            continue;
        fr_rect_px ra = test_text_box(fs, &a);
        fr_rect_px lim = a.clipped ? a.clip : (fr_rect_px){0, 0, w, h};
        if (ra.x0 < lim.x0 - slack_px || ra.y0 < lim.y0 - slack_px || ra.x1 > lim.x1 + slack_px ||
            ra.y1 > lim.y1 + slack_px) {
            fprintf(stderr, "%s: \"%s\" [%.1f %.1f %.1f %.1f] leaves %s [%.0f %.0f %.0f %.0f]\n",
                    what, a.text, ra.x0, ra.y0, ra.x1, ra.y1, a.clipped ? "its clip" : "the image",
                    lim.x0, lim.y0, lim.x1, lim.y1);
            f.outside++;
        }
        for (size_t j = i + 1; j < n; j++) {
            fr_draw_cmd b = fr_drawlist_get(dl, j);
            if (b.kind != FR_DRAW_TEXT)
                continue;
            fr_rect_px rb = test_text_box(fs, &b);
            if (boxes_overlap(ra, rb, slack_px)) {
                fprintf(stderr, "%s: \"%s\" overlaps \"%s\"\n", what, a.text, b.text);
                f.text_text++;
            }
        }
        for (size_t j = 0; j < n; j++) {
            fr_draw_cmd b = fr_drawlist_get(dl, j);
            fr_rect_px rb;
            if (b.kind == FR_DRAW_TEXT || !marker_box(&b, max_marker, &rb))
                continue;
            if (b.clipped && !boxes_overlap(rb, b.clip, 0))
                continue; /* clipped away */
            if (boxes_overlap(ra, rb, slack_px)) {
                fprintf(stderr, "%s: \"%s\" covers a marker at [%.1f %.1f %.1f %.1f]\n", what,
                        a.text, rb.x0, rb.y0, rb.x1, rb.y1);
                f.text_marker++;
            }
        }
    }
    return f;
}

/* Length of the segment (ax, ay)-(bx, by) inside r (Liang-Barsky). */
static double seg_in_rect(double ax, double ay, double bx, double by, fr_rect_px r)
{
    double t0 = 0, t1 = 1, dx = bx - ax, dy = by - ay;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax - r.x0, r.x1 - ax, ay - r.y0, r.y1 - ay};
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = fmax(t0, t);
        else
            t1 = fmin(t1, t);
        if (t0 >= t1)
            return 0;
    }
    return (t1 - t0) * hypot(dx, dy);
}

static bool rect_inside(fr_rect_px in, fr_rect_px out)
{
    return in.x0 >= out.x0 && in.y0 >= out.y0 && in.x1 <= out.x1 && in.y1 <= out.y1;
}

/* A light grey stroke (a grid line) does not hamper reading the text over it. */
static bool is_grid_ink(fr_rgba c)
{
    return c.r == c.g && c.g == c.b && c.r >= 200;
}

double test_text_crossing(const fr_fontset *fs, const fr_drawlist *dl, size_t text_index)
{
    fr_draw_cmd t = fr_drawlist_get(dl, text_index);
    fr_rect_px box = test_text_box(fs, &t);
    float w = box.x1 - box.x0;
    if (!(w > 0))
        return 0;
    /* Ink under an opaque fill drawn later (the legend box) is hidden. */
    size_t from = 0;
    for (size_t j = 0; j < text_index; j++) {
        fr_draw_cmd f = fr_drawlist_get(dl, j);
        if (f.kind != FR_DRAW_FILL || f.fill.a != 255 || f.n_points != 4)
            continue;
        fr_rect_px r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
        for (size_t k = 0; k < 4; k++) {
            r.x0 = fminf(r.x0, f.xy_px[2 * k]), r.y0 = fminf(r.y0, f.xy_px[2 * k + 1]);
            r.x1 = fmaxf(r.x1, f.xy_px[2 * k]), r.y1 = fmaxf(r.y1, f.xy_px[2 * k + 1]);
        }
        if (rect_inside(box, r))
            from = j + 1;
    }
    double len = 0;
    for (size_t j = from; j < text_index; j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind != FR_DRAW_STROKE || !s.clipped || is_grid_ink(s.stroke.color))
            continue;
        size_t n = s.n_points;
        for (size_t k = 0; k + 1 < n + (s.stroke.closed ? 1 : 0); k++) {
            size_t k1 = (k + 1) % n;
            double ax = s.xy_px[2 * k], ay = s.xy_px[2 * k + 1];
            double bx = s.xy_px[2 * k1], by = s.xy_px[2 * k1 + 1];
            if (isnan(ax + ay + bx + by))
                continue;
            len += seg_in_rect(ax, ay, bx, by, box);
        }
    }
    return len / w;
}

bool test_text_in_plot(const fr_fontset *fs, const fr_drawlist *dl, size_t text_index)
{
    fr_draw_cmd t = fr_drawlist_get(dl, text_index);
    if (t.kind != FR_DRAW_TEXT)
        return false;
    fr_rect_px box = test_text_box(fs, &t);
    for (size_t j = 0; j < fr_drawlist_count(dl); j++) {
        fr_draw_cmd s = fr_drawlist_get(dl, j);
        if (s.kind == FR_DRAW_STROKE && s.clipped && !is_grid_ink(s.stroke.color) &&
            rect_inside(box, s.clip))
            return true;
    }
    return false;
}
