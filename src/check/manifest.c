/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The golden manifest (tests/golden/figures.json): read with cJSON, written by hand so that
 * the layout is fixed - 2-space indent, one key per line, entries sorted by (figure, vehicle),
 * numbers in shortest round-trip form - and a review diff shows exactly what changed.
 *
 *   {
 *     "format": "flatride-figures",
 *     "version": 1,
 *     "renderer": "<fingerprint>",
 *     "figures": [
 *       {
 *         "figure": "gain",
 *         "vehicle": "course",
 *         "width": 1600,
 *         "height": 1000,
 *         "pixel_sha256": "<64 hex>",             (none for a check list's data line,
 *                                                   whose width and height are 0)
 *         "data_sha256": "<64 hex>",
 *         "drawlist_sha256": "<64 hex>",          (optional in older manifests)
 *         "invocation": "figure gain -v ...",     (check lists: the list line; part of the key)
 *         "input": "cars/mycar.ini",              (check lists: the vehicle file, if any;
 *                                                   several: "a.ini, b.ini")
 *         "input_sha256": "<64 hex>",
 *         "tolerance": { "max_rms": 3, ... }      (optional; missing keys take the defaults)
 *       }
 *     ]
 *   }
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check_private.h"
#include "flatride/draw.h"
#include "flatride/fileio.h"
#include "flatride/grow.h"
#include "flatride/numfmt.h"
#include "flatride/strbuf.h"

#define MANIFEST_FORMAT "flatride-figures"
enum { MANIFEST_VERSION = 1, MANIFEST_MAX_BYTES = 16 * 1024 * 1024 };

struct fr_check_manifest {
    char *fingerprint;
    fr_check_entry *entries; /* sorted by (figure, vehicle, invocation) */
    size_t count, cap;
};

fr_check_manifest *fr_check_manifest_create(fr_error *err)
{
    fr_check_manifest *m = calloc(1, sizeof *m);
    if (m)
        m->fingerprint = fr_str_dup("");
    if (!m || !m->fingerprint) {
        free(m);
        fr_error_set(err, FR_ERR_NOMEM, "manifest: out of memory");
        return NULL;
    }
    return m;
}

void fr_check_manifest_destroy(fr_check_manifest *m)
{
    if (!m)
        return;
    for (size_t i = 0; i < m->count; i++) {
        free(m->entries[i].figure);
        free(m->entries[i].vehicle);
        free(m->entries[i].invocation);
        free(m->entries[i].input_path);
    }
    free(m->entries);
    free(m->fingerprint);
    free(m);
}

const char *fr_check_manifest_fingerprint(const fr_check_manifest *m)
{
    return m->fingerprint;
}

fr_status fr_check_manifest_set_fingerprint(fr_check_manifest *m, const char *fingerprint,
                                            fr_error *err)
{
    char *d = fr_str_dup(fingerprint ? fingerprint : "");
    if (!d)
        return fr_error_set(err, FR_ERR_NOMEM, "manifest: out of memory");
    free(m->fingerprint);
    m->fingerprint = d;
    return FR_OK;
}

size_t fr_check_manifest_count(const fr_check_manifest *m)
{
    return m->count;
}

const fr_check_entry *fr_check_manifest_at(const fr_check_manifest *m, size_t i)
{
    return i < m->count ? &m->entries[i] : NULL;
}

static const char *or_empty(const char *s) { return s ? s : ""; }

static int entry_cmp(const fr_check_entry *a, const char *fig_b, const char *veh_b,
                     const char *inv_b)
{
    int c = strcmp(a->figure, fig_b);
    if (!c)
        c = strcmp(a->vehicle, veh_b);
    return c ? c : strcmp(or_empty(a->invocation), or_empty(inv_b));
}

/* Index of the first entry not less than (figure, vehicle, invocation). */
static size_t lower_bound(const fr_check_manifest *m, const char *figure, const char *vehicle,
                          const char *invocation)
{
    size_t lo = 0, hi = m->count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (entry_cmp(&m->entries[mid], figure, vehicle, invocation) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

const fr_check_entry *fr_check_manifest_find_case(const fr_check_manifest *m,
                                                  const char *figure, const char *vehicle,
                                                  const char *invocation)
{
    size_t i = lower_bound(m, figure, vehicle, invocation);
    if (i < m->count && entry_cmp(&m->entries[i], figure, vehicle, invocation) == 0)
        return &m->entries[i];
    return NULL;
}

const fr_check_entry *fr_check_manifest_find(const fr_check_manifest *m, const char *figure,
                                             const char *vehicle)
{
    return fr_check_manifest_find_case(m, figure, vehicle, NULL);
}

static bool is_sha256_hex(const char *s)
{
    if (strlen(s) != 64)
        return false;
    for (const char *p = s; *p; p++)
        if (!((*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'f')))
            return false;
    return true;
}

fr_status fr_check_manifest_put(fr_check_manifest *m, const fr_check_entry *e, fr_error *err)
{
    if (!e->figure || !e->vehicle || !e->figure[0] || !e->vehicle[0])
        return fr_error_set(err, FR_ERR_INPUT, "manifest: entry without figure or vehicle");
    const char *inv = e->invocation && e->invocation[0] ? e->invocation : NULL;
    size_t i = lower_bound(m, e->figure, e->vehicle, inv);
    bool exists = i < m->count && entry_cmp(&m->entries[i], e->figure, e->vehicle, inv) == 0;
    fr_check_entry copy = *e;
    copy.figure = fr_str_dup(e->figure);
    copy.vehicle = fr_str_dup(e->vehicle);
    copy.invocation = inv ? fr_str_dup(inv) : NULL;
    copy.input_path = e->input_path && e->input_path[0] ? fr_str_dup(e->input_path) : NULL;
    if (!copy.figure || !copy.vehicle || (inv && !copy.invocation) ||
        (e->input_path && e->input_path[0] && !copy.input_path)) {
        free(copy.figure);
        free(copy.vehicle);
        free(copy.invocation);
        free(copy.input_path);
        return fr_error_set(err, FR_ERR_NOMEM, "manifest: out of memory");
    }
    if (!copy.input_path)
        copy.input_sha256[0] = '\0';
    if (exists) {
        free(m->entries[i].figure);
        free(m->entries[i].vehicle);
        free(m->entries[i].invocation);
        free(m->entries[i].input_path);
        m->entries[i] = copy;
        return FR_OK;
    }
    if (fr_grow((void **)&m->entries, &m->cap, m->count + 1, sizeof *m->entries, 16) != FR_OK) {
        free(copy.figure);
        free(copy.vehicle);
        free(copy.invocation);
        free(copy.input_path);
        return fr_error_set(err, FR_ERR_NOMEM, "manifest: out of memory");
    }
    memmove(&m->entries[i + 1], &m->entries[i], (m->count - i) * sizeof *m->entries);
    m->entries[i] = copy;
    m->count++;
    return FR_OK;
}

/* ---------------------------------------------------------------- reading */

/* Line of the byte at offset (1-based), for messages about malformed JSON. */
static int line_of(const char *text, size_t offset)
{
    int line = 1;
    for (size_t i = 0; i < offset && text[i]; i++)
        if (text[i] == '\n')
            line++;
    return line;
}

static fr_status get_string(const cJSON *obj, const char *key, const char **out, bool required,
                            const char *path, const char *where, fr_error *err)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!it) {
        *out = NULL;
        if (required)
            return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: missing \"%s\"", where, key);
        return FR_OK;
    }
    if (!cJSON_IsString(it) || !it->valuestring)
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: \"%s\" must be a string", where,
                               key);
    *out = it->valuestring;
    return FR_OK;
}

static fr_status get_int(const cJSON *obj, const char *key, int lo, int hi, int *out,
                         const char *path, const char *where, fr_error *err)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!it)
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: missing \"%s\"", where, key);
    /* Range first: converting an out-of-range double to int is undefined. */
    if (!cJSON_IsNumber(it) || !(it->valuedouble >= lo && it->valuedouble <= hi) ||
        it->valuedouble != floor(it->valuedouble))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                               "%s: \"%s\" must be an integer in %d..%d", where, key, lo, hi);
    *out = (int)it->valuedouble;
    return FR_OK;
}

static fr_status get_tolerance(const cJSON *tol, fr_check_thresholds *t, const char *path,
                               const char *where, fr_error *err)
{
    *t = fr_check_thresholds_default();
    if (!cJSON_IsObject(tol))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: \"tolerance\" must be an object",
                               where);
    const struct {
        const char *key;
        double *dst;
        double lo, hi;
    } keys[] = {{"max_rms", &t->max_rms, 0, 255},
                {"min_ssim", &t->min_ssim, -1, 1},
                {"min_window_ssim", &t->min_window_ssim, -1, 1}};
    for (const cJSON *it = tol->child; it; it = it->next) {
        size_t k = 0;
        for (; k < sizeof keys / sizeof keys[0]; k++)
            if (strcmp(it->string, keys[k].key) == 0)
                break;
        bool is_px = strcmp(it->string, "pixel_tolerance") == 0;
        if (k == sizeof keys / sizeof keys[0] && !is_px)
            return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                                   "%s: unknown tolerance \"%s\" (max_rms, min_ssim, "
                                   "min_window_ssim, pixel_tolerance)",
                                   where, it->string);
        double lo = is_px ? 0 : keys[k].lo, hi = is_px ? 255 : keys[k].hi;
        if (!cJSON_IsNumber(it) || !(it->valuedouble >= lo && it->valuedouble <= hi) ||
            (is_px && it->valuedouble != (double)(int)it->valuedouble))
            return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                                   "%s: tolerance \"%s\" must be a number in %g..%g", where,
                                   it->string, lo, hi);
        if (is_px)
            t->pixel_tolerance = (int)it->valuedouble;
        else
            *keys[k].dst = it->valuedouble;
    }
    return FR_OK;
}

static fr_status load_entry(fr_check_manifest *m, const cJSON *item, size_t index,
                            const char *path, fr_error *err)
{
    char where[160];
    snprintf(where, sizeof where, "figures[%zu]", index);
    if (!cJSON_IsObject(item))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: must be an object", where);
    const char *figure, *vehicle, *pix, *data;
    fr_status st = get_string(item, "figure", &figure, true, path, where, err);
    if (st == FR_OK)
        st = get_string(item, "vehicle", &vehicle, true, path, where, err);
    if (st != FR_OK)
        return st;
    /* Names are catalogue and vehicle names: short, printable, one line. */
    const char *names[2] = {figure, vehicle};
    for (int k = 0; k < 2; k++) {
        size_t n = strlen(names[k]);
        bool printable = n > 0 && n < 100;
        for (size_t c = 0; printable && c < n; c++)
            printable = (unsigned char)names[k][c] >= 0x20 && names[k][c] != 0x7f;
        if (!printable)
            return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                                   "%s: \"%s\" must be 1 to 99 printable characters", where,
                                   k ? "vehicle" : "figure");
    }
    /* From here on the entry has a name to point at. */
    snprintf(where, sizeof where, "figures[%zu] (%.60s, %.60s)", index, figure, vehicle);
    fr_check_entry e = {0};
    e.figure = (char *)figure;
    e.vehicle = (char *)vehicle;
    /* A check list's data line draws nothing: no pixel hash, size 0 x 0. */
    const cJSON *inv_item = cJSON_GetObjectItemCaseSensitive(item, "invocation");
    bool data_line = cJSON_IsString(inv_item) && strncmp(inv_item->valuestring, "data ", 5) == 0;
    int min_side = data_line ? 0 : 1;
    st = get_int(item, "width", min_side, FR_IMAGE_MAX_SIDE_PX, &e.width_px, path, where, err);
    if (st == FR_OK)
        st = get_int(item, "height", min_side, FR_IMAGE_MAX_SIDE_PX, &e.height_px, path, where,
                     err);
    pix = NULL;
    if (st == FR_OK)
        st = get_string(item, "pixel_sha256", &pix, !data_line, path, where, err);
    if (st == FR_OK)
        st = get_string(item, "data_sha256", &data, true, path, where, err);
    const char *dlh = NULL, *inv = NULL, *input = NULL, *input_sha = NULL;
    if (st == FR_OK)
        st = get_string(item, "drawlist_sha256", &dlh, false, path, where, err);
    if (st == FR_OK)
        st = get_string(item, "invocation", &inv, false, path, where, err);
    if (st == FR_OK)
        st = get_string(item, "input", &input, false, path, where, err);
    if (st == FR_OK)
        st = get_string(item, "input_sha256", &input_sha, input != NULL, path, where, err);
    if (st != FR_OK)
        return st;
    if ((pix && !is_sha256_hex(pix)) || !is_sha256_hex(data) || (dlh && !is_sha256_hex(dlh)) ||
        (input_sha && !is_sha256_hex(input_sha)))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                               "%s: hashes must be 64 lower-case hex digits", where);
    if (pix)
        memcpy(e.pixel_sha256, pix, FR_SHA256_HEX);
    memcpy(e.data_sha256, data, FR_SHA256_HEX);
    if (dlh)
        memcpy(e.drawlist_sha256, dlh, FR_SHA256_HEX);
    e.invocation = (char *)inv;
    e.input_path = (char *)input;
    if (input && input_sha)
        memcpy(e.input_sha256, input_sha, FR_SHA256_HEX);
    const cJSON *tol = cJSON_GetObjectItemCaseSensitive(item, "tolerance");
    if (tol) {
        e.has_thresholds = true;
        st = get_tolerance(tol, &e.thresholds, path, where, err);
        if (st != FR_OK)
            return st;
    }
    if (fr_check_manifest_find_case(m, figure, vehicle, inv))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "%s: listed twice", where);
    return fr_check_manifest_put(m, &e, err);
}

static fr_status load_root(fr_check_manifest *m, const cJSON *root, const char *path,
                           fr_error *err)
{
    if (!cJSON_IsObject(root))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 1, "not a JSON object");
    const char *format = NULL, *renderer = NULL;
    fr_status st = get_string(root, "format", &format, true, path, "manifest", err);
    if (st != FR_OK)
        return st;
    if (strcmp(format, MANIFEST_FORMAT) != 0)
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                               "format is \"%.80s\", expected \"" MANIFEST_FORMAT "\"", format);
    const cJSON *ver = cJSON_GetObjectItemCaseSensitive(root, "version");
    if (!cJSON_IsNumber(ver) || ver->valuedouble != MANIFEST_VERSION)
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0,
                               "unsupported manifest version (this flatride reads %d)",
                               MANIFEST_VERSION);
    st = get_string(root, "renderer", &renderer, false, path, "manifest", err);
    if (st == FR_OK)
        st = fr_check_manifest_set_fingerprint(m, renderer, err);
    if (st != FR_OK)
        return st;
    const cJSON *figs = cJSON_GetObjectItemCaseSensitive(root, "figures");
    if (!cJSON_IsArray(figs))
        return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "\"figures\" must be an array");
    size_t i = 0;
    for (const cJSON *it = figs->child; it; it = it->next, i++) {
        st = load_entry(m, it, i, path, err);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

fr_check_manifest *fr_check_manifest_parse(const char *text, size_t len, const char *path,
                                           fr_error *err)
{
    if (memchr(text, '\0', len)) {
        size_t at = (size_t)((const char *)memchr(text, '\0', len) - text);
        fr_error_set_at(err, FR_ERR_INPUT, path, line_of(text, at), "NUL byte in a JSON manifest");
        return NULL;
    }
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    /* Only white space may follow the document. */
    if (root && end) {
        for (const char *p = end; p < text + len; p++)
            if (*p != ' ' && *p != '\n' && *p != '\r' && *p != '\t') {
                cJSON_Delete(root);
                root = NULL;
                end = p;
                break;
            }
    }
    if (!root) {
        size_t off = end && end >= text ? (size_t)(end - text) : 0;
        if (off > len)
            off = len;
        fr_error_set_at(err, FR_ERR_INPUT, path, line_of(text, off),
                        len == 0 ? "empty file, expected a JSON manifest" : "malformed JSON");
        return NULL;
    }
    fr_check_manifest *m = fr_check_manifest_create(err);
    if (m && load_root(m, root, path, err) != FR_OK) {
        fr_check_manifest_destroy(m);
        m = NULL;
    }
    cJSON_Delete(root);
    return m;
}

fr_check_manifest *fr_check_manifest_load(const char *path, fr_error *err)
{
    char *text = NULL;
    size_t len = 0;
    if (fr_file_read_regular(path, MANIFEST_MAX_BYTES, &text, &len, err) != FR_OK)
        return NULL;
    fr_check_manifest *m = fr_check_manifest_parse(text, len, path, err);
    free(text);
    return m;
}

/* ---------------------------------------------------------------- writing */

static void json_number(fr_strbuf *sb, double v)
{
    char buf[64];
    fr_fmt_roundtrip(v, buf, sizeof buf);
    fr_strbuf_append(sb, buf);
}

fr_status fr_check_manifest_format(const fr_check_manifest *m, fr_strbuf *sb)
{
    fr_strbuf_append(sb, "{\n  \"format\": \"" MANIFEST_FORMAT "\",\n");
    fr_strbuf_appendf(sb, "  \"version\": %d,\n  \"renderer\": ", MANIFEST_VERSION);
    fr_strbuf_append_json_string(sb, m->fingerprint);
    fr_strbuf_append(sb, ",\n  \"figures\": [");
    for (size_t i = 0; i < m->count; i++) {
        const fr_check_entry *e = &m->entries[i];
        fr_strbuf_append(sb, i ? ",\n    {\n" : "\n    {\n");
        fr_strbuf_append(sb, "      \"figure\": ");
        fr_strbuf_append_json_string(sb, e->figure);
        fr_strbuf_append(sb, ",\n      \"vehicle\": ");
        fr_strbuf_append_json_string(sb, e->vehicle);
        fr_strbuf_appendf(sb, ",\n      \"width\": %d,\n      \"height\": %d,\n", e->width_px,
                          e->height_px);
        if (e->pixel_sha256[0]) /* none for a data line */
            fr_strbuf_appendf(sb, "      \"pixel_sha256\": \"%s\",\n", e->pixel_sha256);
        fr_strbuf_appendf(sb, "      \"data_sha256\": \"%s\"", e->data_sha256);
        if (e->drawlist_sha256[0])
            fr_strbuf_appendf(sb, ",\n      \"drawlist_sha256\": \"%s\"", e->drawlist_sha256);
        if (e->invocation) {
            fr_strbuf_append(sb, ",\n      \"invocation\": ");
            fr_strbuf_append_json_string(sb, e->invocation);
        }
        if (e->input_path) {
            fr_strbuf_append(sb, ",\n      \"input\": ");
            fr_strbuf_append_json_string(sb, e->input_path);
            fr_strbuf_appendf(sb, ",\n      \"input_sha256\": \"%s\"", e->input_sha256);
        }
        if (e->has_thresholds) {
            fr_strbuf_append(sb, ",\n      \"tolerance\": {\n        \"max_rms\": ");
            json_number(sb, e->thresholds.max_rms);
            fr_strbuf_append(sb, ",\n        \"min_ssim\": ");
            json_number(sb, e->thresholds.min_ssim);
            fr_strbuf_append(sb, ",\n        \"min_window_ssim\": ");
            json_number(sb, e->thresholds.min_window_ssim);
            fr_strbuf_appendf(sb, ",\n        \"pixel_tolerance\": %d\n      }",
                              e->thresholds.pixel_tolerance);
        }
        fr_strbuf_append(sb, "\n    }");
    }
    fr_strbuf_append(sb, m->count ? "\n  ]\n}\n" : "]\n}\n");
    return sb->failed ? FR_ERR_NOMEM : FR_OK;
}

fr_status fr_check_manifest_save(const fr_check_manifest *m, const char *path, fr_error *err)
{
    fr_strbuf sb = {0};
    if (fr_check_manifest_format(m, &sb) != FR_OK) {
        fr_strbuf_free(&sb);
        return fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
    }
    fr_status st = fr_file_write_atomic(path, sb.data, sb.len, err);
    fr_strbuf_free(&sb);
    return st;
}
