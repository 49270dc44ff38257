/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: check lists (fr_cli_check_list_load: the line splitter shared with batch
 * files, then the check list's own loop and line parser). The input is the list's text. A
 * refused list gives one line naming the list; an accepted one has a case per figure line,
 * each located "LIST:LINE", and its normalised invocations, written as a list themselves,
 * read back to the same invocations (the manifest key of a line survives reformatting it).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check_list.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char *scratch(int which)
{
    static char paths[2][64];
    if (!paths[which][0])
        snprintf(paths[which], sizeof paths[which], "/tmp/fuzz_check_list.%ld.%d.txt",
                 (long)getpid(), which);
    return paths[which];
}

static void put(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 8192)
        return 0;
    const char *path = scratch(0);
    put(path, data, size);
    fr_cli_check_list list = {0};
    fr_error err;
    fr_error_clear(&err);
    if (fr_cli_check_list_load(path, &list, &err) != FR_OK) {
        if (list.n != 0 || list.cases || !err.message[0] || strchr(err.message, '\n')) {
            fprintf(stderr, "bad refusal: '%s'\n", err.message);
            abort();
        }
        unlink(path);
        return 0;
    }
    if (list.n == 0)
        abort();
    char *again = NULL;
    size_t again_len = 0;
    FILE *mem = open_memstream(&again, &again_len);
    for (size_t i = 0; i < list.n; i++) {
        const fr_check_case *c = &list.cases[i];
        if (!c->vehicle || !c->def || !c->invocation || !c->where ||
            strncmp(c->where, path, strlen(path)) != 0 || c->where[strlen(path)] != ':')
            abort();
        fprintf(mem, "%s\n", c->invocation);
    }
    fclose(mem);
    const char *path2 = scratch(1);
    put(path2, again, again_len);
    fr_cli_check_list back = {0};
    fr_error_clear(&err);
    if (fr_cli_check_list_load(path2, &back, &err) != FR_OK) {
        fprintf(stderr, "the normalised list does not read back: %s\n", err.message);
        abort();
    }
    if (back.n != list.n)
        abort();
    for (size_t i = 0; i < list.n; i++)
        if (strcmp(back.cases[i].invocation, list.cases[i].invocation) != 0) {
            fprintf(stderr, "'%s' reads back as '%s'\n", list.cases[i].invocation,
                    back.cases[i].invocation);
            abort();
        }
    fr_cli_check_list_free(&back);
    fr_cli_check_list_free(&list);
    free(again);
    unlink(path);
    unlink(path2);
    return 0;
}
