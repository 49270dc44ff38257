/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride merge: the outputs of sweep shards back into the unsharded bytes.
 *
 * Shards are contiguous blocks of points, so the inputs are read one at a time, twice: the
 * first pass checks every line of every input and notes its block (first point, count), the
 * second copies the blocks in point order. Memory is one input's text plus one block per
 * input, whatever the number of shards. A line is accepted only when the writer's own line
 * function, given the values read from it, writes the same bytes: merge reads exactly what
 * sweep writes and nothing else. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_private.h"

typedef struct study_header {
    fr_strbuf bytes;  /* line 1 (and CSV line 2) with their ends: what every shard repeats */
    size_t line1_len; /* of bytes, line 1 with its end */
    bool json;
    size_t n_points, n_axes, n_metrics;
    cJSON *study;     /* the first input's study, to name the first member another differs in */
    size_t input;     /* the first input */
} study_header;

typedef struct block {
    size_t first, count, input;
} block;

/* ---- the study header ---- */

static const cJSON *member(const cJSON *o, const char *name, bool string)
{
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(o, name);
    return (string ? cJSON_IsString(m) : cJSON_IsNumber(m)) ? m : NULL;
}

/* A study object as the writer writes it: keys and metrics within the limits, the point count
 * the product of the keys' counts. Fills the counts. */
static bool study_shape(const cJSON *st, study_header *h)
{
    const cJSON *n = member(st, "n_points", false);
    const cJSON *keys = cJSON_GetObjectItemCaseSensitive(st, "keys");
    const cJSON *metrics = cJSON_GetObjectItemCaseSensitive(st, "metrics");
    if (!cJSON_IsObject(st) || !n || !cJSON_IsArray(keys) || !cJSON_IsArray(metrics))
        return false;
    int na = cJSON_GetArraySize(keys), nm = cJSON_GetArraySize(metrics);
    if (na < 1 || na > FR_SWEEP_MAX_AXES || nm < 1 || nm > FR_SWEEP_MAX_METRICS ||
        !(n->valuedouble >= 1 && n->valuedouble <= FR_SWEEP_MAX_POINTS) ||
        n->valuedouble != floor(n->valuedouble))
        return false;
    double product = 1;
    for (int a = 0; a < na; a++) {
        const cJSON *k = cJSON_GetArrayItem(keys, a), *kn = member(k, "n", false);
        if (!member(k, "key", true) || !member(k, "unit", true) || !kn || !(kn->valuedouble >= 1))
            return false;
        product *= kn->valuedouble;
    }
    for (int m = 0; m < nm; m++) {
        const cJSON *mt = cJSON_GetArrayItem(metrics, m);
        if (!member(mt, "name", true) || !member(mt, "unit", true))
            return false;
    }
    if (product != n->valuedouble)
        return false;
    h->n_points = (size_t)n->valuedouble;
    h->n_axes = (size_t)na;
    h->n_metrics = (size_t)nm;
    return true;
}

/* CSV line 2 as the writer makes it from the study. */
static void expected_columns(const cJSON *st, const study_header *h, fr_strbuf *out)
{
    const cJSON *keys = cJSON_GetObjectItemCaseSensitive(st, "keys");
    const cJSON *metrics = cJSON_GetObjectItemCaseSensitive(st, "metrics");
    const char *k[FR_SWEEP_MAX_AXES], *ku[FR_SWEEP_MAX_AXES];
    const char *m[FR_SWEEP_MAX_METRICS], *mu[FR_SWEEP_MAX_METRICS];
    for (size_t a = 0; a < h->n_axes; a++) {
        const cJSON *o = cJSON_GetArrayItem(keys, (int)a);
        k[a] = member(o, "key", true)->valuestring;
        ku[a] = member(o, "unit", true)->valuestring;
    }
    for (size_t i = 0; i < h->n_metrics; i++) {
        const cJSON *o = cJSON_GetArrayItem(metrics, (int)i);
        m[i] = member(o, "name", true)->valuestring;
        mu[i] = member(o, "unit", true)->valuestring;
    }
    fr_sweep_csv_columns(k, ku, h->n_axes, m, mu, h->n_metrics, out);
    fr_strbuf_append_char(out, '\n');
}

/* text[0, len) as one JSON value and nothing after it (cJSON alone stops after the first
 * value and would take "{...}junk" for "{...}"); NULL otherwise. */
static cJSON *parse_whole(const char *text, size_t len)
{
    const char *end = NULL;
    cJSON *v = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    if (v && end != text + len) {
        cJSON_Delete(v);
        v = NULL;
    }
    return v;
}

/* Line 1 (and CSV line 2) of an input: its format, the study's text and the header's length. */
static fr_status split_header(const char *t, size_t len, const char *name, bool *json,
                              const char **study, size_t *study_len, size_t *header_len,
                              size_t *line1_len, fr_error *err)
{
    const char *nl = memchr(t, '\n', len);
    size_t l1 = nl ? (size_t)(nl - t) : len;
    size_t cp = strlen(fr_sweep_csv_study_prefix), jp = strlen(fr_sweep_json_prefix);
    size_t jt = strlen(fr_sweep_json_points);
    if (nl && l1 >= cp && memcmp(t, fr_sweep_csv_study_prefix, cp) == 0) {
        const char *nl2 = memchr(nl + 1, '\n', len - l1 - 1);
        if (!nl2)
            return fr_error_set_at(err, FR_ERR_INPUT, name, 2,
                                   "no column names after the study line (a cut file?)");
        *json = false;
        *study = t + cp, *study_len = l1 - cp;
        *header_len = (size_t)(nl2 - t) + 1;
    } else if (nl && l1 >= jp + jt && memcmp(t, fr_sweep_json_prefix, jp) == 0 &&
               memcmp(t + l1 - jt, fr_sweep_json_points, jt) == 0) {
        *json = true;
        *study = t + jp, *study_len = l1 - jp - jt;
        *header_len = l1 + 1;
    } else {
        return fr_error_set_at(err, FR_ERR_INPUT, name, 1,
                               "not a flatride sweep output (CSV or JSON of flatride sweep)");
    }
    *line1_len = l1 + 1;
    return FR_OK;
}

/* The path of the first member in which b differs from a ("keys[0].last"); false when equal. */
static bool first_difference(const cJSON *a, const cJSON *b, char *path, size_t size)
{
    size_t used = strlen(path);
    if (cJSON_IsObject(a) && cJSON_IsObject(b)) {
        const cJSON *x = a->child, *y = b->child;
        for (; x && y; x = x->next, y = y->next) {
            snprintf(path + used, size - used, "%s%s", used ? "." : "",
                     strcmp(x->string, y->string) == 0 ? x->string : y->string);
            if (strcmp(x->string, y->string) != 0 || first_difference(x, y, path, size))
                return true;
        }
        if (x || y) {
            snprintf(path + used, size - used, "%s%s", used ? "." : "", (x ? x : y)->string);
            return true;
        }
        path[used] = '\0';
        return false;
    }
    if (cJSON_IsArray(a) && cJSON_IsArray(b) && cJSON_GetArraySize(a) == cJSON_GetArraySize(b)) {
        for (int i = 0; i < cJSON_GetArraySize(a); i++) {
            snprintf(path + used, size - used, "[%d]", i);
            if (first_difference(cJSON_GetArrayItem(a, i), cJSON_GetArrayItem(b, i), path, size))
                return true;
        }
        path[used] = '\0';
        return false;
    }
    return !cJSON_Compare(a, b, true);
}

/* A member's value for a message: short ones in full, long ones cut. */
static void shown_value(const cJSON *root, const char *path, char *buf, size_t size)
{
    const cJSON *v = root;
    const char *p = path;
    while (v && *p) {
        if (*p == '[') {
            int i = atoi(p + 1);
            v = cJSON_GetArrayItem(v, i);
            p = strchr(p, ']');
            p = p ? p + 1 : "";
        } else {
            if (*p == '.')
                p++;
            size_t n = strcspn(p, ".[");
            char name[96];
            snprintf(name, sizeof name, "%.*s", (int)n, p);
            v = cJSON_GetObjectItemCaseSensitive(v, name);
            p += n;
        }
    }
    char *text = v ? cJSON_PrintUnformatted(v) : NULL;
    if (!text)
        snprintf(buf, size, "none");
    else if (strlen(text) > 40)
        snprintf(buf, size, "%.36s ...", text);
    else
        snprintf(buf, size, "%s", text);
    cJSON_free(text);
}

static fr_status read_header(const char *t, size_t len, const char *const *names, size_t f,
                             study_header *h, size_t *header_len, fr_error *err)
{
    bool json = false;
    const char *study = NULL;
    size_t study_len = 0, l1 = 0;
    if (split_header(t, len, names[f], &json, &study, &study_len, header_len, &l1, err) != FR_OK)
        return err->status;
    if (h->study) {
        if (json != h->json)
            return fr_error_set_at(err, FR_ERR_INPUT, names[f], 1,
                                   "%s output, %s is %s: a CSV and a JSON sweep do not merge",
                                   json ? "JSON" : "CSV", names[h->input], h->json ? "JSON" : "CSV");
        if (l1 == h->line1_len && memcmp(t, h->bytes.data, l1) == 0) {
            if (*header_len == h->bytes.len && memcmp(t, h->bytes.data, *header_len) == 0)
                return FR_OK;
            return fr_error_set_at(err, FR_ERR_INPUT, names[f], 2,
                                   "the column names differ from %s's", names[h->input]);
        }
        cJSON *other = parse_whole(study, study_len);
        char path[256] = "";
        if (!other || !first_difference(h->study, other, path, sizeof path)) {
            cJSON_Delete(other);
            return fr_error_set_at(err, FR_ERR_INPUT, names[f], 1,
                                   "not a sweep header as flatride writes it");
        }
        char mine[64], theirs[64];
        shown_value(h->study, path, mine, sizeof mine);
        shown_value(other, path, theirs, sizeof theirs);
        cJSON_Delete(other);
        return fr_error_set_at(err, FR_ERR_INPUT, names[f], 1,
                               "not the same study as %s: %s differs (%s here, %s there)",
                               names[h->input], path, theirs, mine);
    }
    h->study = parse_whole(study, study_len);
    if (!h->study || !study_shape(h->study, h)) {
        cJSON_Delete(h->study);
        h->study = NULL;
        return fr_error_set_at(err, FR_ERR_INPUT, names[f], 1,
                               "not a sweep header as flatride writes it");
    }
    h->json = json;
    h->input = f;
    h->line1_len = l1;
    fr_strbuf_append_n(&h->bytes, t, l1);
    if (!json) {
        fr_strbuf cols = {0};
        expected_columns(h->study, h, &cols);
        bool same = !cols.failed && cols.len == *header_len - l1 &&
                    memcmp(cols.data, t + l1, cols.len) == 0;
        fr_strbuf_free(&cols);
        if (!same)
            return fr_error_set_at(err, FR_ERR_INPUT, names[f], 2,
                                   "not the column names of the study on line 1");
        fr_strbuf_append_n(&h->bytes, t + l1, *header_len - l1);
    }
    return h->bytes.failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

/* ---- point lines ---- */

typedef struct cursor {
    const char *p, *end;
} cursor;

static bool expect(cursor *c, const char *lit)
{
    size_t n = strlen(lit);
    if ((size_t)(c->end - c->p) < n || memcmp(c->p, lit, n) != 0)
        return false;
    c->p += n;
    return true;
}

static bool point_number(cursor *c, size_t *out)
{
    size_t v = 0;
    const char *q = c->p;
    while (q < c->end && *q >= '0' && *q <= '9' && q - c->p < 12)
        v = v * 10 + (size_t)(*q++ - '0');
    if (q == c->p)
        return false;
    c->p = q;
    *out = v;
    return true;
}

/* A number token up to the next delimiter; `gap` is what a gap reads as ("" or "null"). */
static bool number_token(cursor *c, const char *gap, bool gap_allowed, double *out)
{
    const char *q = c->p;
    while (q < c->end && *q != ',' && *q != ']')
        q++;
    size_t n = (size_t)(q - c->p);
    char buf[64];
    if (n >= sizeof buf)
        return false;
    memcpy(buf, c->p, n);
    buf[n] = '\0';
    c->p = q;
    if (strcmp(buf, gap) == 0) {
        *out = NAN;
        return gap_allowed;
    }
    char *e;
    *out = strtod(buf, &e);
    return n > 0 && *e == '\0' && isfinite(*out);
}

/* A JSON string at the cursor (the rest of the line but its closing '}'). */
static bool json_note(cursor *c, fr_strbuf *note)
{
    if (c->end - c->p < 3 || c->p[0] != '"' || c->end[-1] != '}')
        return false;
    cJSON *s = parse_whole(c->p, (size_t)(c->end - 1 - c->p));
    bool ok = cJSON_IsString(s);
    if (ok)
        fr_strbuf_append(note, s->valuestring);
    cJSON_Delete(s);
    c->p = c->end - 1;
    return ok;
}

/* A CSV note: the rest of the line, quoted ("" inside) or bare. */
static bool csv_note(cursor *c, fr_strbuf *note)
{
    if (c->p < c->end && *c->p == '"') {
        const char *q = c->p + 1;
        for (; q < c->end; q++) {
            if (*q != '"') {
                fr_strbuf_append_char(note, *q);
            } else if (q + 1 < c->end && q[1] == '"') {
                fr_strbuf_append_char(note, '"');
                q++;
            } else {
                break;
            }
        }
        if (q + 1 != c->end)
            return false;
    } else {
        fr_strbuf_append_n(note, c->p, (size_t)(c->end - c->p));
    }
    c->p = c->end;
    return true;
}

/* Point line [p, end) (no line end, no comma): its point, or false when the writer could not
 * have written it. */
static bool read_point(const study_header *h, const char *p, const char *end, size_t *point,
                       fr_strbuf *scratch)
{
    cursor c = {p, end};
    double x[FR_SWEEP_MAX_AXES], m[FR_SWEEP_MAX_METRICS];
    bool json = h->json;
    if (json && !expect(&c, "{\"point\": "))
        return false;
    if (!point_number(&c, point) || !expect(&c, json ? ", \"x\": [" : ","))
        return false;
    for (size_t a = 0; a < h->n_axes; a++)
        if ((a && !expect(&c, json ? ", " : ",")) || !number_token(&c, "", false, &x[a]))
            return false;
    if (!expect(&c, json ? "], \"metrics\": [" : ","))
        return false;
    for (size_t k = 0; k < h->n_metrics; k++)
        if ((k && !expect(&c, json ? ", " : ",")) ||
            !number_token(&c, json ? "null" : "", true, &m[k]))
            return false;
    if (!expect(&c, json ? "], \"note\": " : ","))
        return false;
    fr_strbuf note = {0};
    bool has_note = !(json ? expect(&c, "null") : c.p == c.end);
    bool ok = !has_note || (json ? json_note(&c, &note) : csv_note(&c, &note));
    if (ok && json)
        ok = expect(&c, "}");
    ok = ok && c.p == c.end && !note.failed && (!has_note || note.len > 0) &&
         strlen(fr_strbuf_cstr(&note)) == note.len;
    if (ok) {
        fr_strbuf_reset(scratch);
        fr_sweep_row_text(json ? FR_SWEEP_JSON : FR_SWEEP_CSV, *point, x, h->n_axes, m,
                          h->n_metrics, has_note ? fr_strbuf_cstr(&note) : NULL, scratch);
        ok = !scratch->failed && scratch->len == (size_t)(end - p) &&
             memcmp(scratch->data, p, scratch->len) == 0;
    }
    fr_strbuf_free(&note);
    return ok;
}

typedef struct sink {
    const fr_sweep_merge_io *io;
    fr_strbuf line; /* the copy of one line with its end, in the second pass */
} sink;

/* Every line after the header: the block of points it holds into *b; with `out` (the second
 * pass) each line is written, with the comma of the merged JSON. */
static fr_status read_points(const study_header *h, const char *t, size_t len,
                             size_t header_len, const char *name, block *b, sink *out,
                             fr_error *err)
{
    const char *end = t + len;
    const char *footer = fr_sweep_json_footer;
    size_t footer_len = strlen(footer);
    int line = h->json ? 1 : 2;
    bool closed = false, comma = false;
    fr_strbuf scratch = {0};
    fr_status st = FR_OK;
    b->count = 0;
    for (const char *p = t + header_len; st == FR_OK && p < end;) {
        line++;
        const char *e = memchr(p, '\n', (size_t)(end - p));
        if (!e) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line, "last line has no end (a cut file?)");
            break;
        }
        size_t n = (size_t)(e - p);
        if (closed) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line, "text after the end");
            break;
        }
        if (h->json && n == footer_len && memcmp(p, footer, n) == 0) {
            if (comma)
                st = fr_error_set_at(err, FR_ERR_INPUT, name, line - 1,
                                     "a comma after the last point");
            closed = true;
            p = e + 1;
            continue;
        }
        if (h->json && b->count && !comma) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line - 1, "no comma after the point");
            break;
        }
        comma = h->json && n && p[n - 1] == ',';
        size_t point;
        if (!read_point(h, p, p + n - comma, &point, &scratch)) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line,
                                 "not a sweep point as flatride writes it");
            break;
        }
        if (point >= h->n_points) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line,
                                 "point %zu of a sweep of %zu points", point, h->n_points);
            break;
        }
        if (b->count && point != b->first + b->count) {
            st = fr_error_set_at(err, FR_ERR_INPUT, name, line,
                                 "point %zu after point %zu: a shard holds consecutive points",
                                 point, b->first + b->count - 1);
            break;
        }
        if (!b->count)
            b->first = point;
        b->count++;
        if (out) {
            fr_strbuf_reset(&out->line);
            fr_strbuf_append_n(&out->line, p, n - comma);
            fr_strbuf_append(&out->line, h->json && point + 1 < h->n_points ? ",\n" : "\n");
            st = out->line.failed
                     ? fr_error_set(err, FR_ERR_NOMEM, "out of memory")
                     : out->io->write(out->io->ctx, out->line.data, out->line.len, err);
        }
        p = e + 1;
    }
    if (st == FR_OK && h->json && !closed)
        st = fr_error_set(err, FR_ERR_INPUT, "%s: no closing ']}' (a cut file?)", name);
    if (st == FR_OK && scratch.failed)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    fr_strbuf_free(&scratch);
    return st;
}

/* ---- the merge ---- */

static int by_first(const void *x, const void *y)
{
    const block *a = x, *b = y;
    if (a->first != b->first)
        return a->first < b->first ? -1 : 1;
    return a->input < b->input ? -1 : a->input > b->input;
}

/* Input f's header and points; with `out`, its lines are written. */
static fr_status read_input(const fr_sweep_merge_io *io, const char *const *names, size_t f,
                            study_header *h, block *b, sink *out, fr_error *err)
{
    const char *t;
    size_t len, header_len;
    if (io->load(io->ctx, f, &t, &len, err) != FR_OK)
        return err->status;
    /* a sweep writes text: a NUL byte anywhere (the study line included, which is copied
     * through) is no shard of flatride's */
    const char *nul = memchr(t, '\0', len);
    fr_status st = FR_OK;
    if (nul) {
        int line = 1;
        for (const char *p = t; p < nul; p++)
            line += *p == '\n';
        st = fr_error_set_at(err, FR_ERR_INPUT, names[f], line,
                             "a NUL byte: not a sweep output as flatride writes it");
    }
    if (st == FR_OK)
        st = read_header(t, len, names, f, h, &header_len, err);
    if (st == FR_OK)
        st = read_points(h, t, len, header_len, names[f], b, out, err);
    if (io->release)
        io->release(io->ctx, f);
    return st;
}

/* The blocks in point order cover every point once; blocks[] holds only non-empty ones. */
static fr_status check_cover(const study_header *h, const block *blocks, size_t n,
                             const char *const *names, fr_error *err)
{
    size_t next = 0;
    for (size_t i = 0; i < n; i++) {
        if (blocks[i].first < next)
            return fr_error_set(err, FR_ERR_INPUT, "point %zu is in %s and in %s",
                                blocks[i].first, names[blocks[i - 1].input],
                                names[blocks[i].input]);
        if (blocks[i].first > next)
            return fr_error_set(err, FR_ERR_INPUT,
                                "point %zu of %zu is in no input (a shard missing?)", next,
                                h->n_points);
        next = blocks[i].first + blocks[i].count;
    }
    if (next < h->n_points)
        return fr_error_set(err, FR_ERR_INPUT,
                            "points %zu..%zu of %zu are in no input (%s)", next,
                            h->n_points - 1, h->n_points,
                            n ? "a shard missing?" : "every input is an empty shard");
    return FR_OK;
}

fr_status fr_sweep_merge_stream(size_t n_inputs, const char *const *names,
                                const fr_sweep_merge_io *io, fr_error *err)
{
    if (n_inputs == 0)
        return fr_error_set(err, FR_ERR_USAGE, "merge needs at least one shard output");
    study_header h = {0};
    block *blocks = malloc(n_inputs * sizeof *blocks);
    size_t n_blocks = 0;
    fr_status st = blocks ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t f = 0; f < n_inputs && st == FR_OK; f++) {
        block b = {.input = f};
        st = read_input(io, names, f, &h, &b, NULL, err);
        if (st == FR_OK && b.count)
            blocks[n_blocks++] = b;
    }
    if (st == FR_OK && n_blocks > 1)
        qsort(blocks, n_blocks, sizeof *blocks, by_first);
    if (st == FR_OK)
        st = check_cover(&h, blocks, n_blocks, names, err);
    if (st == FR_OK)
        st = io->write(io->ctx, h.bytes.data, h.bytes.len, err);
    sink out = {.io = io};
    for (size_t i = 0; i < n_blocks && st == FR_OK; i++) {
        /* the second reading must find the block of the first (the file did not change) */
        block again = {.input = blocks[i].input};
        st = read_input(io, names, blocks[i].input, &h, &again, &out, err);
        if (st == FR_OK && (again.first != blocks[i].first || again.count != blocks[i].count))
            st = fr_error_set(err, FR_ERR_INPUT, "%s: changed while merging",
                              names[blocks[i].input]);
    }
    if (st == FR_OK && h.json) {
        char footer[8];
        int n = snprintf(footer, sizeof footer, "%s\n", fr_sweep_json_footer);
        st = io->write(io->ctx, footer, (size_t)n, err);
    }
    fr_strbuf_free(&out.line);
    fr_strbuf_free(&h.bytes);
    cJSON_Delete(h.study);
    free(blocks);
    return st;
}

/* ---- inputs in memory ---- */

typedef struct memory_io {
    const char *const *texts;
    const size_t *lens;
    fr_strbuf *out;
} memory_io;

static fr_status memory_load(void *ctx, size_t i, const char **text, size_t *len, fr_error *err)
{
    (void)err;
    const memory_io *m = ctx;
    *text = m->texts[i];
    *len = m->lens[i];
    return FR_OK;
}

static fr_status memory_write(void *ctx, const char *bytes, size_t n, fr_error *err)
{
    memory_io *m = ctx;
    fr_strbuf_append_n(m->out, bytes, n);
    return m->out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

fr_status fr_sweep_merge(const char *const *texts, const size_t *lens, const char *const *names,
                         size_t n_inputs, fr_strbuf *out, fr_error *err)
{
    fr_strbuf merged = {0}; /* appended to out only when whole */
    memory_io m = {.texts = texts, .lens = lens, .out = &merged};
    fr_sweep_merge_io io = {.ctx = &m, .load = memory_load, .write = memory_write};
    fr_status st = fr_sweep_merge_stream(n_inputs, names, &io, err);
    if (st == FR_OK) {
        fr_strbuf_append_n(out, merged.data, merged.len);
        if (out->failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    fr_strbuf_free(&merged);
    return st;
}
