/* SPDX-License-Identifier: GPL-3.0-or-later */
/* outformat.h - which file format a figure is written in: --format, else the extension of -o. */
#ifndef FLATRIDE_CLI_OUTFORMAT_H
#define FLATRIDE_CLI_OUTFORMAT_H

#include "flatride/status.h"

typedef enum fr_out_format { FR_OUT_PNG, FR_OUT_SVG, FR_OUT_PDF } fr_out_format;

/* The supported formats as the usage text names them: "png|svg|pdf". */
#define FR_OUT_FORMATS "png|svg|pdf"

/* The format for option (--format, may be NULL) and path (-o, may be NULL). --format wins;
 * otherwise the extension decides (case ignored); neither given: PNG. An unknown --format or
 * extension is FR_ERR_USAGE naming the supported ones. */
fr_status fr_out_format_choose(const char *option, const char *path, fr_out_format *out,
                               fr_error *err);

/* "png", "svg" or "pdf": the file extension of a format (without the dot). */
const char *fr_out_format_ext(fr_out_format f);

#endif
