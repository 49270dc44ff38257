/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "paper.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/image.h"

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

static const length_unit *unit_named(const char *name)
{
    return name ? unit_at(name) : NULL;
}

fr_status fr_paper_length_in(const char *option, const char *text, const char *default_unit,
                             double *inches, int *used, fr_error *err)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || errno == ERANGE || !isfinite(v) || *text == '+' || *text == '-' ||
        isspace((unsigned char)*text))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--%s: '%s' is not a length (a number and in, cm, mm, pt or px)",
                            option, text);
    const length_unit *u = unit_at(end);
    if (u)
        end += 2;
    else if (!(u = unit_named(default_unit)) || isalpha((unsigned char)*end))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--%s: '%s' needs a unit: in, cm, mm, pt or px (e.g. 3.5in)",
                            option, text);
    if (!(v > 0))
        return fr_error_set(err, FR_ERR_USAGE, "--%s: '%s' is not a positive length", option,
                            text);
    *inches = v / u->per_in;
    *used = (int)(end - text);
    return FR_OK;
}

fr_status fr_paper_size_in(const char *text, double *width_in, double *height_in,
                           fr_error *err)
{
    /* The width's unit may be left to the height's: "9x6cm". */
    char *end;
    double w = strtod(text, &end);
    const char *x = end;
    bool w_has_unit = unit_at(x) != NULL;
    if (w_has_unit)
        x += 2;
    if (end == text || (*x != 'x' && *x != 'X'))
        return fr_error_set(err, FR_ERR_USAGE,
                            "--size: '%s' is not WIDTHxHEIGHT with units (e.g. 3.5inx2.5in, "
                            "9x6cm)", text);
    double h_in;
    int used;
    if (fr_paper_length_in("size", x + 1, NULL, &h_in, &used, err) != FR_OK)
        return err->status;
    if (x[1 + used] != '\0')
        return fr_error_set(err, FR_ERR_USAGE, "--size: '%s': unexpected '%s' after the height",
                            text, x + 1 + used);
    const char *h_unit = x + 1 + used - 2;
    char w_text[64];
    int n = (int)(end - text);
    if (n >= (int)sizeof w_text - 3)
        return fr_error_set(err, FR_ERR_USAGE, "--size: '%s' is not WIDTHxHEIGHT", text);
    memcpy(w_text, text, (size_t)n);
    memcpy(w_text + n, w_has_unit ? end : h_unit, 2);
    w_text[n + 2] = '\0';
    (void)w;
    double w_in;
    if (fr_paper_length_in("size", w_text, NULL, &w_in, &used, err) != FR_OK)
        return err->status;
    *width_in = w_in;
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
        int used;
        if (fr_paper_length_in("font-size", font, "pt", &font_in, &used, err) != FR_OK)
            return err->status;
        if (font[used] != '\0')
            return fr_error_set(err, FR_ERR_USAGE, "--font-size: '%s' is not a size (e.g. 8pt)",
                                font);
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
