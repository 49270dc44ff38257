/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "batch_read.h"

#include <stdbool.h>
#include <string.h>

#include "cli.h"

/* One line of f into buf (NUL-terminated, newline kept), its length in *len including any NUL
 * bytes in it; stops at cap - 1 bytes (the caller sees a full buffer). False at end of file. */
static bool read_line(FILE *f, char *buf, size_t cap, size_t *len)
{
    size_t n = 0;
    int c = EOF;
    while (n + 1 < cap && (c = getc(f)) != EOF) {
        buf[n++] = (char)c;
        if (c == '\n')
            break;
    }
    buf[n] = '\0';
    *len = n;
    return n > 0;
}

fr_status fr_cli_batch_next(fr_cli_batch_reader *r, char **words, int *n_words, fr_error *err)
{
    *n_words = 0;
    size_t len;
    while (read_line(r->f, r->line, sizeof r->line, &len)) {
        r->line_no++;
        if (len == sizeof r->line - 1 && r->line[len - 1] != '\n')
            return fr_error_set_at(err, FR_ERR_INPUT, r->shown, r->line_no,
                                   "line longer than %d bytes", (int)sizeof r->line - 2);
        int n;
        if (fr_cli_line_words(r->line, len, r->shown, r->line_no, "batch file", words,
                              FR_BATCH_MAX_WORDS, &n, err) != FR_OK)
            return err->status;
        if (n == 0)
            continue;
        if (strcmp(words[0], "figure") != 0 && strcmp(words[0], "data") != 0)
            return fr_error_set_at(err, FR_ERR_INPUT, r->shown, r->line_no,
                                   "'%s': a batch line is 'figure ...' or 'data ...'", words[0]);
        *n_words = n;
        return FR_OK;
    }
    if (ferror(r->f))
        return fr_error_set(err, FR_ERR_IO, "%s: read error", r->shown);
    return FR_OK;
}
