/* SPDX-License-Identifier: GPL-3.0-or-later */
/* outformat.h - which file format a figure is written in: --format, else the extension of -o. */
#ifndef FLATRIDE_CLI_OUTFORMAT_H
#define FLATRIDE_CLI_OUTFORMAT_H

#include "flatride/output.h"
#include "flatride/status.h"

/* The formats are the figure backends' (flatride/output.h). */
typedef fr_output_format fr_out_format;
#define FR_OUT_PNG FR_OUTPUT_PNG
#define FR_OUT_SVG FR_OUTPUT_SVG
#define FR_OUT_PDF FR_OUTPUT_PDF

/* The supported formats as the usage text names them: "png|svg|pdf". */
#define FR_OUT_FORMATS "png|svg|pdf"

/* The format for option (--format, may be NULL) and path (-o, may be NULL). --format wins;
 * otherwise the extension decides (case ignored); neither given (or path "-", stdout): PNG. An unknown --format or
 * extension is FR_ERR_USAGE naming the supported ones. */
fr_status fr_out_format_choose(const char *option, const char *path, fr_out_format *out,
                               fr_error *err);

/* "png", "svg" or "pdf": the file extension of a format (without the dot). */
const char *fr_out_format_ext(fr_out_format f);

#endif
