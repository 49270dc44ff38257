/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "paper.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/image.h"
#include "flatride/spell.h"
#include "flatride/units.h"

typedef struct length_unit {
    const char *name;
    double per_in; /* units in one inch */
} length_unit;

static const length_unit units[] = {
    {"in", 1.0}, {"cm", 2.54}, {"mm", 25.4}, {"pt", FR_PAPER_PT_PER_IN},
    {"px", FR_PAPER_LPX_PER_IN},
};

static const length_unit *unit_at(const char *p)
{
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strncmp(p, units[i].name, 2) == 0)
            return &units[i];
    return NULL;
}

/* The word of letters at p ("ft" in "3ft"), its length. */
static int word_len(const char *p)
{
    int n = 0;
    while (isalpha((unsigned char)p[n]))
        n++;
    return n;
}

/* The whole of text as one length of option's value: a decimal number (no hex, inf or nan:
 * strtod would read "0x2in" as 2 in) and its unit, or default_unit for a bare number (NULL:
 * a unit is required). what names the part in messages ("the width"); every message names
 * the problem itself: no number, no or an unknown unit, text after it, zero, negative. */
static fr_status length_of(const char *option, const char *what, const char *shown,
                           const char *text, const char *default_unit, double *inches,
                           fr_error *err)
{
    double v;
    const char *end;
    if (!fr_number_scan(text, &v, &end) || !isfinite(v))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--%s: '%s': %s is not a number (a number and in, cm, mm, pt or px, "
                            "e.g. 3.5in)", option, shown, what);
    const length_unit *u = unit_at(end);
    int letters = word_len(end);
    if (u && (letters == 2 || end[2] == 'x' || end[2] == 'X'))
        end += 2;
    else if (letters && *end != 'x' && *end != 'X')
        return fr_error_set(err, FR_ERR_USAGE,
                            "--%s: '%s': '%.*s' is not a unit (in, cm, mm, pt or px)", option,
                            shown, letters, end);
    else if (!(u = default_unit ? unit_at(default_unit) : NULL))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--%s: '%s': %s needs a unit: in, cm, mm, pt or px (e.g. 3.5in)",
                            option, shown, what);
    if (*end != '\0')
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s': unexpected '%s' after %s", option,
                            shown, end, what);
    if (v == 0)
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s': %s is zero", option, shown, what);
    if (v < 0)
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s': %s is negative", option, shown, what);
    *inches = v / u->per_in;
    return FR_OK;
}

fr_status fr_paper_size_in(const char *text, double *width_in, double *height_in,
                           fr_error *err)
{
    /* The width's unit may be left to the height's: "9x6cm". The width is read as far as
     * its number and unit go, so "0x2in" is a zero width, not the hex number 2. */
    double w;
    const char *end;
    if (!fr_number_scan(text, &w, &end) || !isfinite(w))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--size: '%s' is not WIDTHxHEIGHT with units (e.g. 3.5inx2.5in, "
                            "9x6cm)", text);
    const char *x = end;
    const length_unit *w_unit = NULL;
    int letters = word_len(x);
    if (letters >= 2 && (w_unit = unit_at(x)) != NULL && (letters == 2 || x[2] == 'x' ||
                                                          x[2] == 'X'))
        x += 2;
    else
        w_unit = NULL;
    if (*x != 'x' && *x != 'X') {
        if (*x == '\0')
            return fr_error_set(err, FR_ERR_USAGE, "--size: '%s' has no height: give "
                                "WIDTHxHEIGHT (e.g. 3.5inx2.5in, 9x6cm)", text);
        int n = word_len(x);
        if (n > 1 && (x[n - 1] == 'x' || x[n - 1] == 'X'))
            n--; /* "3ftx2in": the word is "ft" */
        if (n)
            return fr_error_set(err, FR_ERR_USAGE,
                                "--size: '%s': '%.*s' is not a unit (in, cm, mm, pt or px)",
                                text, n, x);
        return fr_error_set(err, FR_ERR_USAGE, "--size: '%s': unexpected '%s' after the width "
                            "(give WIDTHxHEIGHT, e.g. 3.5inx2.5in)", text, x);
    }
    double h_in;
    if (length_of("size", "the height", text, x + 1, NULL, &h_in, err) != FR_OK)
        return err->status;
    const length_unit *unit = w_unit ? w_unit : unit_at(x + strlen(x) - 2);
    if (w == 0)
        return fr_error_set(err, FR_ERR_USAGE, "--size: '%s': the width is zero", text);
    if (w < 0)
        return fr_error_set(err, FR_ERR_USAGE, "--size: '%s': the width is negative", text);
    *width_in = w / unit->per_in;
    *height_in = h_in;
    return FR_OK;
}

double fr_paper_default_font_pt(double width_in)
{
    return fr_chart_default_font_pt(width_in);
}

static const char *const paper_options[] = {"size", "font-size", "dpi", "no-title", "legend"};

bool fr_paper_any_given(const fr_args *args, const char **name)
{
    for (size_t i = 0; i < sizeof paper_options / sizeof paper_options[0]; i++)
        if (fr_args_has(args, paper_options[i])) {
            *name = paper_options[i];
            return true;
        }
    return false;
}

static const char *legend_name_at(const void *ctx, size_t i)
{
    return ((const char *const *)ctx)[i];
}

static fr_status legend_mode(const char *text, fr_legend_mode *mode, fr_error *err)
{
    static const char *const names[] = {
        [FR_LEGEND_MODE_AUTO] = "auto", [FR_LEGEND_MODE_INSIDE] = "inside",
        [FR_LEGEND_MODE_OUTSIDE] = "outside", [FR_LEGEND_MODE_NONE] = "none"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(text, names[i]) == 0) {
            *mode = (fr_legend_mode)i;
            return FR_OK;
        }
    const char *near = fr_spell_nearest(text, legend_name_at, names,
                                        sizeof names / sizeof names[0]);
    if (near)
        return fr_error_set(err, FR_ERR_USAGE, "--legend: '%s' is not auto, inside, outside or "
                            "none (did you mean '%s'?)", text, near);
    return fr_error_set(err, FR_ERR_USAGE,
                        "--legend: '%s' is not auto, inside, outside or none", text);
}

static int lpx_of(double inches)
{
    return (int)lround(inches * FR_PAPER_LPX_PER_IN);
}

fr_status fr_paper_look_from_args(const fr_args *a, fr_out_format format, int std_w_lpx,
                                  int std_h_lpx, fr_paper_look *look, fr_error *err)
{
    *look = (fr_paper_look){.scale = 1.0};
    const char *size = fr_args_value(a, "size"), *dpi_text = fr_args_value(a, "dpi");
    const char *font = fr_args_value(a, "font-size"), *legend = fr_args_value(a, "legend");
    bool vector = format != FR_OUT_PNG;
    if (size && (fr_args_has(a, "width") || fr_args_has(a, "height")))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--size and --width/--height: give the size one way");
    if (dpi_text && fr_args_has(a, "scale"))
        return fr_error_set(err, FR_ERR_USAGE, "--dpi and --scale: give the resolution one way");
    if (dpi_text && vector)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--dpi is for PNG (an SVG or PDF has no pixels; --size sets its size)");
    if (size && fr_args_has(a, "scale"))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--size takes --dpi for the resolution, not --scale");
    if (fr_args_image_size(a, std_w_lpx, std_h_lpx, &look->width_lpx, &look->height_lpx,
                           &look->scale, err) != FR_OK)
        return err->status;
    if (vector && fr_args_has(a, "scale"))
        return fr_error_set(err, FR_ERR_USAGE, "--scale is for PNG (use --size or --font-size)");
    double width_in = 0, height_in = 0;
    if (size) {
        if (fr_paper_size_in(size, &width_in, &height_in, err) != FR_OK)
            return err->status;
        look->width_lpx = lpx_of(width_in);
        look->height_lpx = lpx_of(height_in);
        look->typeset_on = true;
    } else if (vector && !look->width_lpx && !look->height_lpx) {
        /* A figure for a document, not a slide: 6.4 in wide at the entry's aspect. */
        width_in = 6.4;
        height_in = width_in * std_h_lpx / std_w_lpx;
        look->width_lpx = lpx_of(width_in);
        look->height_lpx = lpx_of(height_in);
        look->typeset_on = true;
    }
    if (size || dpi_text) {
        long dpi = FR_PAPER_DEFAULT_DPI;
        if (dpi_text && fr_args_int("dpi", dpi_text, (long)ceil(FR_CHART_SCALE_MIN * 96),
                                    (long)(FR_CHART_SCALE_MAX * 96), &dpi, err) != FR_OK)
            return err->status;
        look->scale = vector ? 1.0 : (double)dpi / FR_PAPER_LPX_PER_IN;
    }
    double font_pt = 0;
    if (font) {
        double font_in;
        if (length_of("font-size", "the size", font, font, "pt", &font_in, err) != FR_OK)
            return err->status;
        font_pt = font_in * FR_PAPER_PT_PER_IN;
        if (font_pt < 4 || font_pt > 72)
            return fr_error_set(err, FR_ERR_USAGE, "--font-size: %g pt is outside 4..72 pt",
                                font_pt);
        look->typeset_on = true;
    } else if (look->typeset_on) {
        font_pt = fr_paper_default_font_pt(width_in);
    }
    if (font_pt > 0)
        look->typeset.font_lpx = (float)(font_pt * FR_PAPER_LPX_PER_IN / FR_PAPER_PT_PER_IN);
    if (fr_args_has(a, "no-title"))
        look->typeset.no_title = look->typeset_on = true;
    if (legend) {
        if (legend_mode(legend, &look->typeset.legend, err) != FR_OK)
            return err->status;
        look->typeset_on = true;
    }
    int w = look->width_lpx ? look->width_lpx : std_w_lpx;
    int h = look->height_lpx ? look->height_lpx : std_h_lpx;
    fr_error size_err = {0};
    if (fr_chart_image_size(w, h, look->scale, NULL, NULL, &size_err) != FR_OK)
        return fr_error_set(err, FR_ERR_USAGE, "%s", size_err.message);
    return FR_OK;
}
