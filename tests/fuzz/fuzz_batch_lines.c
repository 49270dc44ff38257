/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: batch files as `flatride batch` reads them (fr_cli_batch_next: line
 * length, the line splitter shared with check lists, the command word), without running the
 * commands. The input is the file. Every command read has at most FR_BATCH_MAX_WORDS words,
 * the first "figure" or "data", each word UTF-8 text without control characters, on a line
 * after the last one; reading stops at the end or at one error of one line "<batch>:LINE: ...".
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch_read.h"
#include "flatride/utf8.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536)
        return 0;
    FILE *f = fmemopen(size ? (void *)data : (void *)"", size, "rb");
    if (!f)
        return 0;
    fr_cli_batch_reader *r = malloc(sizeof *r);
    if (!r) {
        fclose(f);
        return 0;
    }
    *r = (fr_cli_batch_reader){.f = f, .shown = "<batch>"};
    int last_line = 0;
    for (;;) {
        char *words[FR_BATCH_MAX_WORDS];
        int n = -1;
        fr_error err;
        fr_error_clear(&err);
        if (fr_cli_batch_next(r, words, &n, &err) != FR_OK) {
            if (strncmp(err.message, "<batch>:", 8) != 0 || strchr(err.message, '\n')) {
                fprintf(stderr, "bad message: '%s'\n", err.message);
                abort();
            }
            break;
        }
        if (n == 0)
            break;
        if (n < 0 || n > FR_BATCH_MAX_WORDS || r->line_no <= last_line ||
            (strcmp(words[0], "figure") != 0 && strcmp(words[0], "data") != 0))
            abort();
        last_line = r->line_no;
        for (int i = 0; i < n; i++) {
            size_t at;
            char what[64];
            if (fr_text_first_fault(words[i], strlen(words[i]), &at, what, sizeof what)) {
                fprintf(stderr, "word %d of line %d: %s\n", i, r->line_no, what);
                abort();
            }
        }
    }
    free(r);
    fclose(f);
    return 0;
}
