/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * batch_read.h - the lines of a batch file as commands, read one at a time (a batch may come
 * from a pipe, so it is never read whole): each line is checked and split by
 * fr_cli_line_words, the splitter check lists share, and must be a 'figure ...' or
 * 'data ...' command.
 */
#ifndef FLATRIDE_CLI_BATCH_READ_H
#define FLATRIDE_CLI_BATCH_READ_H

#include <stdio.h>

#include "flatride/status.h"

enum { FR_BATCH_MAX_WORDS = 128, FR_BATCH_MAX_LINE = 8192 };

typedef struct fr_cli_batch_reader {
    FILE *f;
    const char *shown;            /* the file's name in messages ("<stdin>") */
    int line_no;                  /* the line last read, 1-based */
    char line[FR_BATCH_MAX_LINE]; /* its text; the words point into it */
} fr_cli_batch_reader;

/* The next command: the words of the next line that is neither blank nor a comment, the first
 * being "figure" or "data"; *n_words = 0 at the end of the file. FR_ERR_INPUT
 * "shown:LINE: ..." for a line that is too long, not text, badly quoted or not a command;
 * FR_ERR_IO for a read error. words has room for FR_BATCH_MAX_WORDS. */
fr_status fr_cli_batch_next(fr_cli_batch_reader *r, char **words, int *n_words, fr_error *err);

#endif
