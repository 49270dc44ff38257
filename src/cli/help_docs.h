/* SPDX-License-Identifier: GPL-3.0-or-later */
/* help_docs.h - the documents made from the commands' option tables (commands.c), so that
 * the man page, the shell completions and the option list cannot drift from what the parser
 * takes: `flatride help --options | --man | --completion bash|zsh`. */
#ifndef FLATRIDE_CLI_HELP_DOCS_H
#define FLATRIDE_CLI_HELP_DOCS_H

#include <stdio.h>

#include "flatride/status.h"

/* One line per option of every command:
 * "COMMAND\t--LONG\t-S|\tMETAVAR|\tHELP\tonce|repeatable". */
void fr_cli_print_option_list(FILE *f);
/* The man page flatride(1) in roff, a section per command. */
void fr_cli_print_man(FILE *f);
/* A completion script for shell ("bash" or "zsh"); FR_ERR_USAGE for another. */
fr_status fr_cli_print_completion(FILE *f, const char *shell, fr_error *err);

#endif
