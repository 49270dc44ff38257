/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "flatride/strbuf.h"
#include "flatride/utf8.h"
#include "flatride/vehicle.h"

int fr_cli_fail(const fr_error *err)
{
    fprintf(stderr, "flatride: %s\n", err->message[0] ? err->message : fr_status_text(err->status));
    return err->status == FR_ERR_USAGE ? FR_EXIT_USAGE : FR_EXIT_FAILURE;
}

fr_vehicle *fr_cli_vehicle(const char *spec, const char *fallback, const char *const *sets,
                           int n_sets, fr_error *err)
{
    return fr_cli_vehicle_warn(spec, fallback, sets, n_sets, true, err);
}

fr_vehicle *fr_cli_vehicle_warn(const char *spec, const char *fallback, const char *const *sets,
                                int n_sets, bool warn_on_stderr, fr_error *err)
{
    const char *name = spec ? spec : (fallback ? fallback : "course");
    fr_vehicle *v = fr_vehicle_load_spec(name, err);
    if (!v)
        return NULL;
    for (int i = 0; i < n_sets; i++) {
        if (fr_vehicle_set(v, sets[i], err) != FR_OK) {
            fr_vehicle_destroy(v);
            return NULL;
        }
    }
    /* values outside the plausible range load and compute, with a warning each */
    fr_strbuf warn = {0};
    if (warn_on_stderr && fr_vehicle_warnings(v, &warn) > 0)
        for (const char *p = fr_strbuf_cstr(&warn); *p;) {
            const char *nl = strchr(p, '\n');
            fprintf(stderr, "flatride: %.*s\n", (int)(nl - p), p);
            p = nl + 1;
        }
    fr_strbuf_free(&warn);
    return v;
}

fr_status fr_cli_shard(const char *text, unsigned *k, unsigned *n, fr_error *err)
{
    unsigned long kk = 0, nn = 0;
    char tail = 0;
    if (!text || sscanf(text, "%lu/%lu%c", &kk, &nn, &tail) != 2 || text[0] == '-' ||
        !strchr(text, '/') || strchr(text, '/')[1] == '-' || nn == 0 || nn > 1000000 ||
        kk < 1 || kk > nn)
        return fr_error_set(err, FR_ERR_USAGE,
                            "--shard: '%s' is not K/N with 1 <= K <= N <= 1000000", text ? text : "");
    *k = (unsigned)kk;
    *n = (unsigned)nn;
    return FR_OK;
}

void fr_cli_vehicles_free(fr_cli_vehicle_set *vs)
{
    for (int i = 0; i < vs->n; i++)
        fr_vehicle_destroy(vs->vehicles[i]);
    vs->n = 0;
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

fr_status fr_cli_vehicles(const char *const *specs, int n, const char *fallback,
                          const char *const *sets, int n_sets, const char *units,
                          fr_cli_vehicle_set *out, fr_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 1 || n > 8)
        return fr_error_set(err, FR_ERR_USAGE, "compare 1 to 8 vehicles, not %d", n);
    fr_unit_system system = FR_UNITS_SI;
    if (units && !fr_unit_system_parse(units, &system))
        return fr_error_set(err, FR_ERR_USAGE, "--units: '%s' is not si or imperial", units);
    for (int i = 0; i < n; i++) {
        fr_vehicle *v = fr_cli_vehicle(specs[i], fallback, sets, n_sets, err);
        if (!v) {
            fr_cli_vehicles_free(out);
            return err->status;
        }
        out->vehicles[out->n++] = v;
        if (i == 0 && !units)
            system = fr_vehicle_unit_system(v);
        char set[64];
        snprintf(set, sizeof set, "vehicle.units=%s", fr_unit_system_name(system));
        if (fr_vehicle_set(v, set, err) != FR_OK) {
            fr_cli_vehicles_free(out);
            return err->status;
        }
    }
    for (int i = 0; i < n; i++) {
        bool twin = false;
        for (int j = 0; j < n; j++)
            twin = twin || (j != i && strcmp(fr_vehicle_title(out->vehicles[i]),
                                              fr_vehicle_title(out->vehicles[j])) == 0);
        const char *src = fr_vehicle_source(out->vehicles[i]);
        if (strncmp(src, "builtin:", 8) == 0)
            src += 8;
        if (twin)
            snprintf(out->names[i], sizeof out->names[i], "%s (%s)",
                     fr_vehicle_title(out->vehicles[i]), base_name(src));
        else
            snprintf(out->names[i], sizeof out->names[i], "%s", fr_vehicle_title(out->vehicles[i]));
        out->names_p[i] = out->names[i];
    }
    return FR_OK;
}

/* Split a line into words at blanks; single or double quotes group words. */
int fr_cli_split_words(char *line, char **words, int max, const char **problem)
{
    int n = 0;
    char *p = line, *w = line;
    while (*p) {
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '#')
            break;
        if (n == max) {
            *problem = "too many words";
            return -1;
        }
        words[n++] = w;
        while (*p && *p != ' ' && *p != '\t') {
            if (*p == '"' || *p == '\'') {
                char q = *p++;
                while (*p && *p != q)
                    *w++ = *p++;
                if (*p != q) {
                    *problem = "unterminated quote";
                    return -1;
                }
                p++;
            } else {
                *w++ = *p++;
            }
        }
        if (*p)
            p++;
        *w++ = '\0';
    }
    return n;
}

bool fr_cli_wants_help(int argc, char **argv)
{
    return argc == 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"));
}

fr_status fr_cli_line_words(char *line, size_t len, const char *path, int line_no,
                            const char *kind, char **words, int max, int *n_words,
                            fr_error *err)
{
    *n_words = 0;
    /* The same care as a vehicle file: a byte order mark before the first line, LF or CRLF
     * line ends, and nothing that is not UTF-8 text. */
    if (line_no == 1 && len >= 3 && memcmp(line, "\xEF\xBB\xBF", 3) == 0) {
        line += 3;
        len -= 3;
    }
    if (len && line[len - 1] == '\n')
        line[--len] = '\0';
    if (len && line[len - 1] == '\r')
        line[--len] = '\0';
    size_t bad_at;
    char what[64];
    if (fr_text_first_fault(line, len, &bad_at, what, sizeof what))
        return fr_error_set_at(err, FR_ERR_INPUT, path, line_no, "%s at byte %zu: not a text %s",
                               what, bad_at + 1, kind);
    const char *problem = NULL;
    int n = fr_cli_split_words(line, words, max, &problem);
    if (n < 0)
        return fr_error_set_at(err, FR_ERR_INPUT, path, line_no, "%s", problem);
    *n_words = n;
    return FR_OK;
}
