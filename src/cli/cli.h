/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cli.h - the subcommands of the flatride command and what they share. */
#ifndef FLATRIDE_CLI_H
#define FLATRIDE_CLI_H

#include <stdbool.h>

#include "args.h"
#include "flatride/figures.h"
#include "flatride/status.h"

/* Exit codes: 0 success, 1 the work failed, 2 usage error. */
enum { FR_EXIT_OK = 0, FR_EXIT_FAILURE = 1, FR_EXIT_USAGE = 2 };

/* Print "flatride: <message>" on stderr and return the exit code for err's status. */
int fr_cli_fail(const fr_error *err);

/* The vehicle named by -v (fr_vehicle_load_spec; NULL = fallback_builtin),
 * with every --set applied in order. Caller destroys. */
fr_vehicle *fr_cli_vehicle(const char *spec, const char *fallback_builtin,
                           const char *const *sets, int n_sets, fr_error *err);
/* The same, its plausible-range warnings on stderr only when warn_on_stderr (--quiet). */
fr_vehicle *fr_cli_vehicle_warn(const char *spec, const char *fallback_builtin,
                                const char *const *sets, int n_sets, bool warn_on_stderr,
                                fr_error *err);

/* Several -v vehicles (each with every --set), in one unit system: `units` ("si" |
 * "imperial") or, when NULL, the first vehicle's. names: the titles, or the file names where
 * two titles are the same. */
typedef struct fr_cli_vehicle_set {
    fr_vehicle *vehicles[8];
    char names[8][160];
    const char *names_p[8];   /* pointers into names */
    int n;
} fr_cli_vehicle_set;
fr_status fr_cli_vehicles(const char *const *specs, int n, const char *fallback_builtin,
                          const char *const *sets, int n_sets, const char *units,
                          fr_cli_vehicle_set *out, fr_error *err);
void fr_cli_vehicles_free(fr_cli_vehicle_set *vs);

/* --shard K/N: shard K (1-based) of N. */
fr_status fr_cli_shard(const char *text, unsigned *k, unsigned *n, fr_error *err);

/* argv is exactly "--help" or "-h". */
bool fr_cli_wants_help(int argc, char **argv);

/* Split a line in place into at most max words at blanks (batch files, check lists); single
 * or double quotes group words; '#' outside a word starts a comment. Returns the count, or
 * -1 with *problem set ("too many words", "unterminated quote"). */
int fr_cli_split_words(char *line, char **words, int max, const char **problem);

/* One line of a batch file or check list (kind: "batch file", "check list"), in place: a
 * UTF-8 byte order mark before line 1 and a trailing LF or CRLF are dropped (so a file
 * from any editor reads the same), the text is checked as a vehicle
 * file's is (strict UTF-8, no control characters) and split into words, *n_words of them
 * (0 for a blank or comment line). FR_ERR_INPUT with "path:line_no: ..." on a fault. */
fr_status fr_cli_line_words(char *line, size_t len, const char *path, int line_no,
                            const char *kind, char **words, int max, int *n_words,
                            fr_error *err);

int fr_cmd_figure(int argc, char **argv);   /* flatride figure NAME ... */
int fr_cmd_data(int argc, char **argv);     /* flatride data NAME ... */
int fr_cmd_batch(int argc, char **argv);    /* flatride batch FILE */
int fr_cmd_list(int argc, char **argv);     /* flatride list */
int fr_cmd_vehicle(int argc, char **argv);  /* flatride vehicle list|show|keys */
int fr_cmd_version(int argc, char **argv);  /* flatride --version */
int fr_cmd_report(int argc, char **argv);   /* flatride report ... */
int fr_cmd_check(int argc, char **argv);    /* flatride check ... */
int fr_cmd_sweep(int argc, char **argv);    /* flatride sweep KEY=RANGE ... --metric ... */
int fr_cmd_merge(int argc, char **argv);    /* flatride merge SHARD... -o FILE */
int fr_cmd_help(int argc, char **argv);     /* flatride help --help */

#endif
