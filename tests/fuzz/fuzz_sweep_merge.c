/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: merging sweep shard outputs (fr_sweep_merge, CSV and JSON). The input is
 * up to FUZZ_MAX_SHARDS shard files separated by a line "%%" (the part before each separator
 * keeps its final newline). A refused merge gives one line; an accepted one is a sweep output
 * as fr_sweep_write writes them (a reader refuses what its writer could not have written):
 * text without NUL bytes, for JSON one JSON document, for CSV a study line and then rows of
 * the header's number of fields; and flatride reads it back: merged again on its own it gives the same bytes.
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "flatride/strbuf.h"
#include "flatride/sweep.h"

enum { FUZZ_MAX_SHARDS = 8 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The first "\n%%\n" in data[from, size), or NULL. */
static const uint8_t *find_separator(const uint8_t *data, size_t from, size_t size)
{
    for (size_t i = from; i + 4 <= size; i++)
        if (memcmp(data + i, "\n%%\n", 4) == 0)
            return data + i;
    return NULL;
}

static void refusal_ok(const fr_error *err)
{
    if (!err->message[0] || strchr(err->message, '\n')) {
        fprintf(stderr, "bad refusal: '%s'\n", err->message);
        abort();
    }
}

/* Fields of the CSV line at p (to its newline), '"' quoting commas; *next: the line after. */
static size_t csv_fields(const char *p, const char *end, const char **next)
{
    size_t n = 1;
    bool quoted = false;
    for (; p < end && (*p != '\n' || quoted); p++) {
        if (*p == '"')
            quoted = !quoted;
        else if (*p == ',' && !quoted)
            n++;
    }
    *next = p < end ? p + 1 : end;
    return n;
}

/* Whether text is shaped as fr_sweep_write writes a sweep (see the comment at the top). */
static bool written_shape(const char *text, size_t len, const char **why)
{
    if (memchr(text, '\0', len)) {
        *why = "a NUL byte";
        return false;
    }
    if (text[0] == '{') {
        cJSON *doc = cJSON_ParseWithLength(text, len);
        bool ok = doc && cJSON_IsArray(cJSON_GetObjectItemCaseSensitive(doc, "points"));
        cJSON_Delete(doc);
        *why = "not a JSON document with points";
        return ok;
    }
    const char *p = text, *end = text + len;
    /* the study line ("# flatride sweep {...}") comes before the column header */
    if (len > 1 && p[0] == '#') {
        const char *nl = memchr(p, '\n', len);
        p = nl ? nl + 1 : end;
    }
    size_t want = csv_fields(p, end, &p);
    while (p < end)
        if (csv_fields(p, end, &p) != want) {
            *why = "a CSV row with another number of fields than the header";
            return false;
        }
    return true;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 65536)
        return 0;
    char *texts[FUZZ_MAX_SHARDS];
    size_t lens[FUZZ_MAX_SHARDS];
    const char *names[FUZZ_MAX_SHARDS] = {"s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8"};
    size_t n = 0, start = 0;
    while (n < FUZZ_MAX_SHARDS) {
        const uint8_t *hit = NULL;
        if (n + 1 < FUZZ_MAX_SHARDS)
            hit = find_separator(data, start, size);
        size_t end = hit ? (size_t)(hit - data) + 1 : size;
        /* NUL-terminated like fr_file_read's text, which is how the command reads a shard */
        texts[n] = malloc(end - start + 1);
        if (!texts[n])
            break;
        memcpy(texts[n], data + start, end - start);
        texts[n][end - start] = '\0';
        lens[n++] = end - start;
        if (!hit)
            break;
        start = end + 3; /* past "%%\n" */
    }
    fr_strbuf out = {0};
    fr_error err;
    fr_error_clear(&err);
    if (fr_sweep_merge((const char *const *)texts, lens, names, n, &out, &err) == FR_OK) {
        const char *once = fr_strbuf_cstr(&out);
        size_t once_len = out.len;
        const char *why = NULL;
        if (!written_shape(once, once_len, &why)) {
            fprintf(stderr, "the merge accepted and wrote what no sweep writes: %s\n", why);
            abort();
        }
        fr_strbuf again = {0};
        fr_error_clear(&err);
        if (fr_sweep_merge(&once, &once_len, names, 1, &again, &err) != FR_OK) {
            fprintf(stderr, "a merged output does not merge again: %s\n", err.message);
            abort();
        }
        if (again.len != once_len || memcmp(fr_strbuf_cstr(&again), once, once_len) != 0) {
            fprintf(stderr, "merging a merged output changes it\n");
            abort();
        }
        fr_strbuf_free(&again);
    } else if (err.status != FR_ERR_NOMEM) {
        refusal_ok(&err);
    }
    fr_strbuf_free(&out);
    for (size_t i = 0; i < n; i++)
        free(texts[i]);
    return 0;
}
