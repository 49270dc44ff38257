/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Axis ranges and tick label density: as many labels as fit without overlapping. */
#include <math.h>

#include "flatride/numfmt.h"
#include "layout.h"

double axis_to_px(const axis_layout *a, double v)
{
    double f0 = a->lo, f1 = a->hi, fv = v;
    if (a->log) {
        if (!(v > 0))
            return NAN;
        f0 = log10(a->lo);
        f1 = log10(a->hi);
        fv = log10(v);
    }
    if (!isfinite(fv))
        return NAN;
    double u = (fv - f0) / (f1 - f0);
    if (isnan(u))
        return NAN;
    /* Limit far-away values: the visible part of a segment to such a point changes by far
     * less than a pixel, and arithmetic on the result stays finite. */
    if (u > 1e9)
        u = 1e9;
    if (u < -1e9)
        u = -1e9;
    return a->p0 + u * (a->p1 - a->p0);
}

/* Do the labelled ticks fit along the axis without overlapping? */
static bool labels_fit(emit_ctx *ctx, const axis_layout *a, bool vertical)
{
    const chart_theme *th = &ctx->th;
    double prev_pos = NAN, prev_half = 0;
    for (size_t i = 0; i < a->ticks.n; i++) {
        const chart_tick *t = &a->ticks.t[i];
        if (!t->labelled)
            continue;
        double pos = axis_to_px(a, t->value);
        double half;
        if (vertical) {
            fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, th->tick_px, t->label);
            half = (m.ascent_px + m.descent_px) / 2 + th->gap_px * 0.25;
        } else {
            fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, th->tick_px, t->label);
            half = m.width_px / 2 + th->gap_px;
        }
        if (!isnan(prev_pos) && fabs(pos - prev_pos) < half + prev_half)
            return false;
        prev_pos = pos;
        prev_half = half;
    }
    return true;
}

static size_t labelled_count(const chart_ticks *t)
{
    size_t c = 0;
    for (size_t i = 0; i < t->n; i++)
        c += t->t[i].labelled;
    return c;
}

/* Last resort when even the coarsest choice overlaps: keep every k-th label. */
static void thin_labels(emit_ctx *ctx, axis_layout *a, bool vertical)
{
    chart_ticks orig = a->ticks;
    for (size_t k = 2; k < CHART_TICKS_MAX; k++) {
        a->ticks = orig;
        size_t seen = 0;
        for (size_t i = 0; i < a->ticks.n; i++) {
            chart_tick *t = &a->ticks.t[i];
            if (!t->labelled)
                continue;
            if (seen++ % k != 0) {
                t->labelled = false;
                t->label[0] = '\0';
            }
        }
        if (labels_fit(ctx, a, vertical) || labelled_count(&a->ticks) <= 1)
            return;
    }
}

/* A range too narrow to hold a labelled tick gets labels at its ends. */
static void label_ends(axis_layout *a)
{
    if (labelled_count(&a->ticks) > 0 || CHART_TICKS_MAX - a->ticks.n < 2)
        return;
    double ends[2] = {a->lo, a->hi};
    chart_ticks t = a->ticks;
    a->ticks.n = 0;
    chart_tick lo_t = {.value = ends[0], .major = true, .labelled = true};
    chart_tick hi_t = {.value = ends[1], .major = true, .labelled = true};
    double span = a->hi - a->lo;
    int sig = a->log ? 3 : (int)fmax(2, ceil(log10(fmax(fabs(a->lo), fabs(a->hi)) / span)) + 2);
    if (sig > 12)
        sig = 12;
    fr_fmt_sig(ends[0], sig, lo_t.label, sizeof lo_t.label);
    fr_fmt_sig(ends[1], sig, hi_t.label, sizeof hi_t.label);
    a->ticks.t[a->ticks.n++] = lo_t;
    for (size_t i = 0; i < t.n; i++)
        a->ticks.t[a->ticks.n++] = t.t[i];
    a->ticks.t[a->ticks.n++] = hi_t;
}

static void measure_extent(emit_ctx *ctx, axis_layout *a, bool vertical)
{
    float ext = 0;
    for (size_t i = 0; i < a->ticks.n; i++) {
        const chart_tick *t = &a->ticks.t[i];
        if (!t->labelled)
            continue;
        fr_text_metrics m = ctx_measure(ctx, FR_FONT_REGULAR, ctx->th.tick_px, t->label);
        float e = vertical ? m.width_px : m.ascent_px + m.descent_px;
        if (e > ext)
            ext = e;
    }
    a->tick_label_extent_px = ext;
}

static void choose_log(emit_ctx *ctx, axis_layout *a, data_extent ext, bool vertical,
                       bool keep_range)
{
    const fr_axis_spec *s = a->spec;
    if (!keep_range) {
        if (s->min < s->max) {
            a->lo = s->min;
            a->hi = s->max;
        } else {
            chart_auto_range_log(ext.lo, ext.hi, &a->lo, &a->hi);
        }
    }
    int first = chart_log_first_level(a->lo, a->hi), last = chart_log_last_level(a->lo, a->hi);
    for (int level = first; level <= last; level++) {
        chart_ticks_log(a->lo, a->hi, level, &a->ticks);
        if (labels_fit(ctx, a, vertical))
            return;
    }
    thin_labels(ctx, a, vertical);
}

static void choose_linear(emit_ctx *ctx, axis_layout *a, data_extent ext, bool vertical,
                          bool keep_range)
{
    const fr_axis_spec *s = a->spec;
    const chart_theme *th = &ctx->th;
    double length = fabs(a->p1 - a->p0);
    double spacing = vertical ? th->tick_space_v_px : th->tick_space_h_px;
    int max_int = (int)floor(length / spacing);
    if (max_int > 10)
        max_int = 10;
    if (max_int < 1)
        max_int = 1;
    bool fixed = keep_range || s->min < s->max;
    if (!keep_range && fixed) {
        a->lo = s->min;
        a->hi = s->max;
    }
    for (int mi = max_int; mi >= 1; mi--) {
        if (fixed) {
            a->step = s->tick_step > 0 ? s->tick_step : chart_nice_step(a->hi - a->lo, mi);
        } else if (s->tick_step > 0) {
            double lo = ext.lo, hi = ext.hi;
            if (s->include_zero)
                lo = fmin(lo, 0), hi = fmax(hi, 0);
            a->step = s->tick_step;
            a->lo = floor(lo / a->step + 1e-9) * a->step;
            a->hi = ceil(hi / a->step - 1e-9) * a->step;
            if (!(a->hi > a->lo))
                a->hi = a->lo + a->step;
        } else {
            chart_auto_range_linear(ext.lo, ext.hi, mi, s->include_zero, &a->lo, &a->hi, &a->step);
        }
        chart_ticks_linear(a->lo, a->hi, a->step, &a->ticks);
        if (labels_fit(ctx, a, vertical))
            return;
        if (s->tick_step > 0)
            break;
    }
    thin_labels(ctx, a, vertical);
}

void axis_choose(emit_ctx *ctx, axis_layout *a, data_extent ext, bool vertical, bool keep_range)
{
    if (isnan(ext.lo) || isnan(ext.hi)) {
        ext.lo = a->log ? 1 : 0;
        ext.hi = a->log ? 10 : 1;
    }
    if (a->log)
        choose_log(ctx, a, ext, vertical, keep_range);
    else
        choose_linear(ctx, a, ext, vertical, keep_range);
    label_ends(a);
    if (!a->show_tick_labels)
        for (size_t i = 0; i < a->ticks.n; i++) {
            a->ticks.t[i].labelled = false;
            a->ticks.t[i].label[0] = '\0';
        }
    measure_extent(ctx, a, vertical);
}
