/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "outformat.h"

#include <string.h>
#include <strings.h>

static const char *const names[] = {"png", "svg", "pdf"};
enum { N_FORMATS = sizeof names / sizeof names[0] };

const char *fr_out_format_ext(fr_out_format f)
{
    return fr_output_ext(f);
}

static int format_of(const char *name)
{
    for (int i = 0; i < N_FORMATS; i++)
        if (strcasecmp(name, names[i]) == 0)
            return i;
    return -1;
}

fr_status fr_out_format_choose(const char *option, const char *path, fr_out_format *out,
                               fr_error *err)
{
    *out = FR_OUT_PNG;
    if (option) {
        int f = format_of(option);
        if (f < 0)
            return fr_error_set(err, FR_ERR_USAGE,
                                "--format: '%s' is not a figure format (png, svg or pdf)", option);
        *out = (fr_out_format)f;
        return FR_OK;
    }
    if (!path || !*path || strcmp(path, "-") == 0)
        return FR_OK; /* no file name to go by: PNG unless --format says otherwise */
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    int f = dot && dot != base ? format_of(dot + 1) : -1;
    if (f < 0)
        return fr_error_set(err, FR_ERR_USAGE,
                            "%s: unknown figure format %s%s%s (supported: .png, .svg, .pdf, or "
                            "--format png|svg|pdf)", path, dot && dot != base ? "'" : "",
                            dot && dot != base ? dot : "(no extension)",
                            dot && dot != base ? "'" : "");
    *out = (fr_out_format)f;
    return FR_OK;
}
