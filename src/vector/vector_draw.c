/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Display-list commands as cairo paths, fills and glyphs, following the PNG renderer's
 * drawing model (render.h) so the vector figure is the same chart. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/drawgeom.h"
#include "flatride/grow.h"
#include "vector_internal.h"

static fr_status grow(void **buf, size_t *cap, size_t need, size_t elem, fr_error *err)
{
    fr_status st = fr_grow(buf, cap, need, elem, 256);
    if (st == FR_ERR_LIMIT)
        return fr_error_set(err, st, "vector: path too large");
    if (st != FR_OK)
        return fr_error_set(err, st, "vector: out of memory");
    return FR_OK;
}

static void set_color(cairo_t *cr, fr_rgba c)
{
    cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

/* ---- strokes ---------------------------------------------------------------------------- */

/* Append one piece (finite points, no repeats) to the path; segments outside lim are left
 * out, which breaks the piece there. */
static void path_piece(cairo_t *cr, const double *pts, size_t n, bool closed, const double lim[4])
{
    size_t n_seg = closed ? n : n - 1;
    bool pen = false, whole = true;
    for (size_t i = 0; i < n_seg; i++) {
        const double *a = pts + 2 * i, *b = pts + 2 * ((i + 1) % n);
        double c0[2], c1[2], t0, t1;
        if (!fr_clip_segment(lim, a, b, c0, c1, &t0, &t1)) {
            pen = false, whole = false;
            continue;
        }
        bool w0 = t0 == 0, w1 = t1 == 1; /* the ends are a and b themselves */
        if (!pen || !w0)
            cairo_move_to(cr, c0[0], c0[1]);
        cairo_line_to(cr, c1[0], c1[1]);
        pen = w1;
        whole = whole && w0 && w1;
    }
    if (closed && whole)
        cairo_close_path(cr);
}

static fr_status draw_stroke(fr_vector_writer *w, cairo_t *cr, const fr_draw_cmd *cmd,
                             const double box[4], fr_error *err)
{
    const fr_stroke_style *st = &cmd->stroke;
    const fr_stroke_shape shape = fr_stroke_shape_of(st);
    if (shape.invisible)
        return FR_OK;
    double width = shape.width_px;
    double hw = width / 2;
    /* Far enough out that no visible pixel changes, near enough for cairo's 24.8 fixed point. */
    double m = hw + 64.0;
    const double lim[4] = {box[0] - m, box[1] - m, box[2] + m, box[3] + m};

    fr_status rc = grow((void **)&w->pts, &w->cap_pts, 2 * cmd->n_points + 4, sizeof(double), err);
    if (rc != FR_OK)
        return rc;
    cairo_new_path(cr);
    size_t i = 0;
    while (i < cmd->n_points) {
        double *pts = w->pts;
        bool closed;
        size_t n = fr_stroke_next_piece(cmd, &shape, &i, pts, &closed);
        if (n < 2)
            continue;
        if (st->snap && !closed)
            fr_stroke_square_ends(pts, n, hw); /* on the piece only (not every dash), as in the PNG */
        path_piece(cr, pts, n, closed, lim);
    }
    set_color(cr, st->color);
    cairo_set_line_width(cr, width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_dash(cr, shape.dash_px, shape.n_dash, 0);
    cairo_stroke(cr);
    return FR_OK;
}

/* ---- fills ------------------------------------------------------------------------------ */

static void draw_fill(cairo_t *cr, const fr_draw_cmd *cmd)
{
    if (cmd->fill.a == 0 || cmd->n_points < 3)
        return;
    cairo_new_path(cr);
    cairo_move_to(cr, cmd->xy_px[0], cmd->xy_px[1]);
    for (size_t i = 1; i < cmd->n_points; i++)
        cairo_line_to(cr, cmd->xy_px[2 * i], cmd->xy_px[2 * i + 1]);
    cairo_close_path(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    set_color(cr, cmd->fill);
    cairo_fill(cr);
}

/* ---- text ------------------------------------------------------------------------------- */

static fr_status draw_text(fr_vector_writer *w, cairo_t *cr, const fr_draw_cmd *cmd,
                           fr_error *err)
{
    const fr_text_style *ts = &cmd->text_style;
    if (ts->color.a == 0)
        return FR_OK;
    size_t len = strlen(cmd->text);
    if (grow((void **)&w->shaped, &w->cap_glyphs, len + 1, sizeof *w->shaped, err) != FR_OK)
        return err->status;
    /* the three scratch arrays share one capacity */
    size_t cap = w->cap_glyphs;
    cairo_glyph_t *g = realloc(w->glyphs, cap * sizeof *g);
    if (g)
        w->glyphs = g;
    cairo_text_cluster_t *cl = g ? realloc(w->clusters, cap * sizeof *cl) : NULL;
    if (cl)
        w->clusters = cl;
    if (!g || !cl)
        return fr_error_set(err, FR_ERR_NOMEM, "vector: out of memory");
    size_t n;
    fr_text_metrics m;
    fr_status st = fr_text_shape(w->fonts, ts->font, ts->size_px, cmd->text, w->shaped, &n, &m,
                                 err);
    if (st != FR_OK)
        return st;
    if (n == 0)
        return FR_OK;
    /* The anchor and the whole-pixel origin exactly as the PNG renderer computes them. */
    bool rot = ts->rotation_deg == 90;
    long gx, gy;
    if (!fr_text_origin(ts, &m, cmd->xy_px[0], cmd->xy_px[1], &gx, &gy))
        return FR_OK;
    /* One cluster per code point: the PDF maps every glyph back to its character. */
    size_t at = 0;
    for (size_t i = 0; i < n; i++) {
        uint32_t cp;
        size_t used = fr_utf8_decode(cmd->text + at, len - at, &cp);
        w->glyphs[i] = (cairo_glyph_t){.index = w->shaped[i].glyph_index,
                                       .x = w->shaped[i].x_px, .y = 0};
        w->clusters[i] = (cairo_text_cluster_t){.num_bytes = (int)used, .num_glyphs = 1};
        at += used;
    }
    cairo_save(cr);
    cairo_translate(cr, (double)gx, (double)gy);
    if (rot)
        cairo_rotate(cr, -M_PI / 2); /* reading bottom to top */
    cairo_set_font_face(cr, w->faces[ts->font]);
    /* the size the text layer measured with (1/64 px) */
    cairo_set_font_size(cr, fr_text_size_26_6(ts->size_px) / 64.0);
    set_color(cr, ts->color);
    cairo_show_text_glyphs(cr, cmd->text, (int)len, w->glyphs, (int)n, w->clusters, (int)n, 0);
    cairo_restore(cr);
    return FR_OK;
}

fr_status fr_vector_draw_list(fr_vector_writer *w, cairo_t *cr, const fr_drawlist *dl,
                              fr_error *err)
{
    if (fr_drawlist_status(dl, err) != FR_OK)
        return err->status;
    int width = fr_drawlist_width(dl), height = fr_drawlist_height(dl);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);

    set_color(cr, fr_drawlist_background(dl));
    cairo_rectangle(cr, 0, 0, width, height);
    cairo_fill(cr);
    for (size_t i = 0, n = fr_drawlist_count(dl); i < n; i++) {
        fr_draw_cmd cmd = fr_drawlist_get(dl, i);
        double box[4];
        if (!fr_draw_visible_box(&cmd, width, height, box))
            continue;
        cairo_save(cr);
        if (cmd.clipped) {
            cairo_rectangle(cr, box[0], box[1], box[2] - box[0], box[3] - box[1]);
            cairo_clip(cr);
        }
        fr_status st = FR_OK;
        switch (cmd.kind) {
        case FR_DRAW_STROKE: st = draw_stroke(w, cr, &cmd, box, err); break;
        case FR_DRAW_FILL: draw_fill(cr, &cmd); break;
        case FR_DRAW_TEXT: st = draw_text(w, cr, &cmd, err); break;
        default: st = fr_error_set(err, FR_ERR_INPUT, "vector: unknown draw command %d",
                                   (int)cmd.kind);
        }
        cairo_restore(cr);
        if (st != FR_OK)
            return st;
        if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
            return fr_error_set(err, FR_ERR_RENDER, "cairo: %s",
                                cairo_status_to_string(cairo_status(cr)));
    }
    return FR_OK;
}
