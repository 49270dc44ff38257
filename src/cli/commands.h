/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * commands.h - the table of flatride's commands: what main dispatches on, each command's
 * option table (the one its parser is given) and what its positional words name on disk.
 * `flatride help --files` prints the file-naming part of it, so that a test walks every
 * command and option that reads or writes a file without a list of its own that could drift.
 */
#ifndef FLATRIDE_CLI_COMMANDS_H
#define FLATRIDE_CLI_COMMANDS_H

#include <stddef.h>
#include <stdio.h>

#include "args.h"

typedef struct fr_cli_command {
    const char *name;
    int (*run)(int argc, char **argv);
    const fr_option *options; /* NULL: the command takes no options */
    const size_t *n_options;
    fr_io_role positional;    /* what its positional words name (FR_IO_NONE: not files) */
    const char *example;      /* words that make a complete run with no files given (tests) */
} fr_cli_command;

const fr_cli_command *fr_cli_command_find(const char *name);
/* The table in order, aliases ("--version", "-V") included. */
size_t fr_cli_command_count(void);
const fr_cli_command *fr_cli_command_at(size_t i);
/* The command nearest to a misspelt one ("reprot" -> "report"), or NULL. */
const char *fr_cli_command_nearest(const char *name);
/* One line per file-naming option, positional role and example, tab-separated:
 * "COMMAND OPTION ROLE once|repeatable", "COMMAND (positional) ROLE", "COMMAND example WORDS". */
void fr_cli_print_files(FILE *f);
/* One line per quantity of the descriptor table (flatride/quantity_list.h), tab-separated:
 * "ID KIND SI_UNIT NAME MEANING REFERENCE" (NAME and REFERENCE may be empty). */
void fr_cli_print_quantities(FILE *f);

/* The option tables of the commands (defined beside each command). */
extern const fr_option fr_cli_figure_options[];
extern const size_t fr_cli_figure_n_options;
extern const fr_option fr_cli_batch_options[];
extern const size_t fr_cli_batch_n_options;
extern const fr_option fr_cli_report_options[];
extern const size_t fr_cli_report_n_options;
extern const fr_option fr_cli_check_options[];
extern const size_t fr_cli_check_n_options;
extern const fr_option fr_cli_sweep_options[];
extern const size_t fr_cli_sweep_n_options;
extern const fr_option fr_cli_merge_options[];
extern const size_t fr_cli_merge_n_options;
extern const fr_option fr_cli_list_options[];
extern const size_t fr_cli_list_n_options;
extern const fr_option fr_cli_vehicle_options[];
extern const size_t fr_cli_vehicle_n_options;
extern const fr_option fr_cli_version_options[];
extern const size_t fr_cli_version_n_options;
extern const fr_option fr_cli_help_options[];
extern const size_t fr_cli_help_n_options;

#endif
