/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * args.h - the command line as options (in any order) and positional words.
 *
 * Each subcommand declares its options in a table; fr_args_parse accepts "--name value",
 * "--name=value", "-x value", flags without values, "--" to end options, and reports an
 * unknown or incomplete option, or one that is not repeatable given twice, as a usage error
 * (exit 2).
 */
#ifndef FLATRIDE_CLI_ARGS_H
#define FLATRIDE_CLI_ARGS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "flatride/status.h"

enum { FR_ARGS_MAX_POSITIONAL = 1024, FR_ARGS_MAX_REPEAT = 64 };

/* What an option's value (or a command's positional words) names on disk, so that one check
 * (io_guard.c) can refuse an output that is an input, for every command and option. */
typedef enum fr_io_role {
    FR_IO_NONE = 0,
    FR_IO_IN_VEHICLE,    /* -v: a vehicle file when fr_vehicle_spec_is_file, else a built-in */
    FR_IO_IN_BATCH,      /* a batch file ("-": stdin) */
    FR_IO_IN_CHECK_LIST, /* a check list */
    FR_IO_IN_MANIFEST,   /* a checksum manifest: read, or written with --update */
    FR_IO_IN_BASELINE,   /* a directory of baseline PNGs: read, or written with --update */
    FR_IO_IN_TEMPLATES,  /* a templates directory */
    FR_IO_IN_SHARD,      /* a shard's output, read by merge */
    FR_IO_OUT_FILE,      /* a file written ("-": stdout) */
    FR_IO_OUT_DIR,       /* a directory written */
    FR_IO_ROLE_COUNT
} fr_io_role;

typedef struct fr_option {
    const char *long_name;  /* "width" for --width */
    char short_name;        /* 'o' for -o, or 0 */
    bool takes_value;
    bool repeatable;        /* --set may be given many times */
    const char *help;       /* one line; "PX" style metavariable first if it takes a value */
    fr_io_role io;          /* what the value names on disk (FR_IO_NONE: nothing) */
} fr_option;

typedef struct fr_args {
    const fr_option *options;
    size_t n_options;
    /* per option: how often given and the values (repeatable options keep all) */
    int count[32];
    const char *values[32][FR_ARGS_MAX_REPEAT];
    const char *positional[FR_ARGS_MAX_POSITIONAL];
    int n_positional;
} fr_args;

/* Parse argv[0..argc) (the words after the subcommand). */
fr_status fr_args_parse(fr_args *args, const fr_option *options, size_t n_options, int argc,
                        char **argv, fr_error *err);

/* One help line per option ("  -o, --output   FILE  ..."), as every command's --help shows
 * them. */
void fr_args_print_options(FILE *f, const fr_option *options, size_t n_options);

bool fr_args_has(const fr_args *args, const char *long_name);
/* Last value of an option, or NULL. */
const char *fr_args_value(const fr_args *args, const char *long_name);
/* All values of a repeatable option. */
int fr_args_values(const fr_args *args, const char *long_name, const char *const **values);

/* How often an option was given (a non-repeatable one: 0 or 1). */
int fr_args_count(const fr_args *args, const char *long_name);

/* Strict number parsing for option values: the whole word, finite, within [min, max]. */
fr_status fr_args_int(const char *option, const char *text, long min, long max, long *out,
                      fr_error *err);
fr_status fr_args_double(const char *option, const char *text, double min, double max,
                         double *out, fr_error *err);

/* --width, --height and --scale of a drawing command: *w_lpx and *h_lpx are 0 when not given,
 * *scale keeps the caller's default when not given. The image they make (default_w_lpx and
 * default_h_lpx standing in for a size not given) is checked against the chart's limits, so
 * a bad size is a usage error before anything is computed. */
fr_status fr_args_image_size(const fr_args *args, int default_w_lpx, int default_h_lpx,
                             int *w_lpx, int *h_lpx, double *scale, fr_error *err);

#endif
