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

/* Whether -v spec names a vehicle file rather than a built-in: it contains '/' or ends in
 * ".ini", or it is no built-in's name and a file of that name exists. */
bool fr_cli_vehicle_is_file(const char *spec);

/* The vehicle named by -v (a built-in name or an INI file path; NULL = fallback_builtin),
 * with every --set applied in order. Caller destroys. */
fr_vehicle *fr_cli_vehicle(const char *spec, const char *fallback_builtin,
                           const char *const *sets, int n_sets, fr_error *err);

/* argv is exactly "--help" or "-h". */
bool fr_cli_wants_help(int argc, char **argv);

/* Split a line in place into at most max words at blanks (batch files, check lists); single
 * or double quotes group words; '#' outside a word starts a comment. Returns the count, or
 * -1 with *problem set ("too many words", "unterminated quote"). */
int fr_cli_split_words(char *line, char **words, int max, const char **problem);

int fr_cmd_figure(int argc, char **argv);   /* flatride figure NAME ... */
int fr_cmd_data(int argc, char **argv);     /* flatride data NAME ... */
int fr_cmd_batch(int argc, char **argv);    /* flatride batch FILE */
int fr_cmd_list(int argc, char **argv);     /* flatride list */
int fr_cmd_vehicle(int argc, char **argv);  /* flatride vehicle list|show|keys */
int fr_cmd_version(int argc, char **argv);  /* flatride --version */
int fr_cmd_report(int argc, char **argv);   /* flatride report ... */
int fr_cmd_check(int argc, char **argv);    /* flatride check ... */

#endif
