/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parsing one key's value (number with unit, list, text, choice, integer) and slot defaults. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "flatride/utf8.h"
#include "vehicle_private.h"

/* Beyond this an SI value is certainly a typo (1e308 lb would overflow any model). */
#define FR_VALUE_LIMIT 1e12

void fr_slot_clear(fr_slot *s)
{
    free(s->raw);
    free(s->list);
    free(s->text);
    memset(s, 0, sizeof *s);
}

/* Trim blanks; cut a trailing " # comment" (inih removes " ; comment" itself). */
static void clean_value(const char *in, char *out, size_t out_size, bool cut_hash)
{
    while (*in == ' ' || *in == '\t')
        in++;
    snprintf(out, out_size, "%s", in);
    if (cut_hash) {
        char *h = strchr(out, '#');
        if (h && (h == out || h[-1] == ' ' || h[-1] == '\t'))
            *h = '\0';
    }
    size_t n = strlen(out);
    while (n > 0 && (out[n - 1] == ' ' || out[n - 1] == '\t' || out[n - 1] == '\r'))
        out[--n] = '\0';
}

static fr_status check_value(const fr_key_def *k, double si, const char *shown, fr_error *err)
{
    if (fabs(si) > FR_VALUE_LIMIT)
        return fr_error_set(err, FR_ERR_INPUT, "is out of range: %s", shown);
    switch (k->check) {
    case FR_CHECK_POSITIVE:
        if (!(si > 0.0))
            return fr_error_set(err, FR_ERR_INPUT, "must be greater than zero, got %s", shown);
        break;
    case FR_CHECK_NONNEG:
        if (!(si >= 0.0))
            return fr_error_set(err, FR_ERR_INPUT, "must not be negative, got %s", shown);
        break;
    case FR_CHECK_ZETA:
        if (!(si >= 0.0 && si < 2.0))
            return fr_error_set(err, FR_ERR_INPUT, "must be in [0, 2), got %s", shown);
        break;
    case FR_CHECK_FINITE:
    case FR_CHECK_NONE:
        break;
    }
    /* the range every model resolves (vehicle_keys.c) */
    const double lo = k->info.range.hard_min, hi = k->info.range.hard_max;
    if ((isfinite(lo) && si < lo) || (isfinite(hi) && si > hi)) {
        const char *su = fr_unit_kind_si(k->info.kind);
        return fr_error_set(err, FR_ERR_INPUT,
                            "is outside the range flatride's models can resolve (%g to %g%s%s), "
                            "got %s",
                            lo, hi, su[0] ? " " : "", su, shown);
    }
    return FR_OK;
}

static bool looks_numeric(const char *tok)
{
    if (*tok == '+' || *tok == '-')
        tok++;
    if (*tok == '.')
        tok++;
    return isdigit((unsigned char)*tok) != 0;
}

static fr_status parse_list(const fr_key_def *k, const char *text, fr_slot *out, fr_error *err)
{
    enum { MAX_ITEMS = 256 };
    char buf[512];
    snprintf(buf, sizeof buf, "%s", text);
    /* A range "0.5..25 Hz" (a band) is the list "0.5, 25 Hz". */
    for (char *dd = strstr(buf, ".."); dd; dd = strstr(dd, "..")) {
        dd[0] = ',';
        dd[1] = ' ';
    }
    char *tokens[MAX_ITEMS + 1];
    size_t nt = 0;
    char *save = NULL;
    for (char *p = strtok_r(buf, ", \t", &save); p; p = strtok_r(NULL, ", \t", &save)) {
        if (nt == MAX_ITEMS + 1)
            return fr_error_set(err, FR_ERR_INPUT, "has more than %d values", MAX_ITEMS);
        tokens[nt++] = p;
    }
    size_t nnum = 0;
    while (nnum < nt && looks_numeric(tokens[nnum]))
        nnum++;
    /* "0.5, 25Hz": the unit glued to the last number is the list's unit. */
    char glued[128] = "";
    if (nnum > 0 && nnum == nt) {
        char *last = tokens[nnum - 1], *end = NULL;
        (void)strtod(last, &end);
        if (end && end != last && *end && isalpha((unsigned char)*end)) {
            snprintf(glued, sizeof glued, "%s", end);
            *end = '\0';
            tokens[nt++] = glued;
        }
    }
    if (nnum == 0)
        return fr_error_set(err, FR_ERR_INPUT, "needs a list of numbers (e.g. %s), got '%s'",
                            k->info.default_text, text);
    if (nnum > FR_SWEEP_MAX_VALUES)
        return fr_error_set(err, FR_ERR_INPUT,
                            "has %zu values; a sweep has at most %d (one curve, colour and "
                            "legend line each)",
                            nnum, FR_SWEEP_MAX_VALUES);
    char unit[128] = "";
    for (size_t i = nnum; i < nt; i++) {
        if (looks_numeric(tokens[i]))
            return fr_error_set(err, FR_ERR_INPUT,
                                "needs the numbers first and one unit at the end, got '%s'", text);
        size_t len = strlen(unit);
        snprintf(unit + len, sizeof unit - len, "%s%s", len ? " " : "", tokens[i]);
    }
    double *vals = malloc(nnum * sizeof *vals);
    if (!vals)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    const fr_unit *u = NULL;
    for (size_t i = 0; i < nnum; i++) {
        char item[256];
        snprintf(item, sizeof item, "%s %s", tokens[i], unit);
        fr_status st = fr_quantity_parse(item, k->info.kind, &vals[i], &u, err);
        if (st == FR_OK)
            st = check_value(k, vals[i], item, err);
        if (st != FR_OK) {
            free(vals);
            return st;
        }
    }
    out->list = vals;
    out->n_list = nnum;
    out->unit = u;
    return FR_OK;
}

static fr_status parse_choice(const fr_key_def *k, const char *text, fr_slot *out, fr_error *err)
{
    const char *c = k->info.choices;
    while (*c) {
        const char *bar = strchr(c, '|');
        size_t len = bar ? (size_t)(bar - c) : strlen(c);
        if (strlen(text) == len && strncasecmp(text, c, len) == 0) {
            out->text = malloc(len + 1);
            if (!out->text)
                return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
            memcpy(out->text, c, len);
            out->text[len] = '\0';
            return FR_OK;
        }
        c += len + (bar ? 1 : 0);
    }
    /* "metric" and "us" are common names of the two systems */
    fr_unit_system sys;
    if (strcmp(k->info.name, "units") == 0 && fr_unit_system_parse(text, &sys)) {
        out->text = fr_str_dup(fr_unit_system_name(sys));
        return out->text ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    char list[160];
    size_t n = 0;
    for (const char *p = k->info.choices; *p && n + 3 < sizeof list; p++) {
        if (*p == '|') {
            list[n++] = ',';
            list[n++] = ' ';
        } else {
            list[n++] = *p;
        }
    }
    list[n] = '\0';
    return fr_error_set(err, FR_ERR_INPUT, "must be one of %s, got '%s'", list, text);
}

static fr_status parse_integer(const char *text, fr_slot *out, fr_error *err)
{
    const double max = 9007199254740992.0; /* 2^53: exact in a double */
    if (*text == '\0')
        return fr_error_set(err, FR_ERR_INPUT, "has no value (needs an integer)");
    double v = 0.0;
    for (const char *p = text; *p; p++) {
        if (!isdigit((unsigned char)*p))
            return fr_error_set(err, FR_ERR_INPUT, "needs a non-negative integer, got '%s'",
                                text);
        v = v * 10.0 + (*p - '0');
        if (v > max)
            return fr_error_set(err, FR_ERR_INPUT, "is out of range (at most 2^53): '%s'", text);
    }
    out->value = v;
    return FR_OK;
}

fr_status fr_vehicle_parse_value(const fr_key_def *k, const char *value, fr_slot *out,
                                 fr_error *err)
{
    char text[512];
    memset(out, 0, sizeof *out);
    bool numeric = k->info.type == FR_KEY_NUMBER || k->info.type == FR_KEY_LIST ||
                   k->info.type == FR_KEY_INTEGER || k->info.type == FR_KEY_CHOICE;
    clean_value(value ? value : "", text, sizeof text, numeric);
    switch (k->info.type) {
    case FR_KEY_NUMBER: {
        const fr_unit *u = NULL;
        fr_status st = fr_quantity_parse(text, k->info.kind, &out->value, &u, err);
        if (st == FR_OK)
            st = check_value(k, out->value, text, err);
        if (st != FR_OK)
            return st;
        out->unit = u;
        return FR_OK;
    }
    case FR_KEY_LIST:
        return parse_list(k, text, out, err);
    case FR_KEY_TEXT: {
        if (text[0] == '\0' && strcmp(k->info.name, "name") == 0)
            return fr_error_set(err, FR_ERR_INPUT, "is empty");
        /* Files and --set alike: the text goes into HTML, JSON, SVG titles and back into an
         * INI file, all of which need valid UTF-8 without control characters. */
        size_t at;
        char what[64];
        if (fr_text_first_fault(text, strlen(text), &at, what, sizeof what))
            return fr_error_set(err, FR_ERR_INPUT, "has %s at byte %zu; text must be UTF-8 "
                                "without control characters", what, at + 1);
        /* Written back as "key = ;..." it would read as a comment: refuse it here so that
         * every vehicle flatride accepts can be shown and loaded again unchanged. */
        if (text[0] == ';' || text[0] == '#')
            return fr_error_set(err, FR_ERR_INPUT,
                                "may not start with '%c' (it starts a comment in INI files)",
                                text[0]);
        out->text = fr_str_dup(text);
        return out->text ? FR_OK : fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    case FR_KEY_CHOICE:
        return parse_choice(k, text, out, err);
    case FR_KEY_INTEGER:
        return parse_integer(text, out, err);
    }
    return fr_error_set(err, FR_ERR_INPUT, "has an unsupported type");
}

fr_status fr_vehicle_check_number(const fr_key_def *k, const char *text, double si,
                                  fr_error *err)
{
    char shown[512];
    clean_value(text, shown, sizeof shown, true);
    return check_value(k, si, shown, err);
}

/* Default of a key into a cleared slot: NaN / empty list / default text when none. */
fr_status fr_slot_set_default(const fr_key_def *k, fr_slot *s)
{
    fr_slot_clear(s);
    s->value = NAN;
    if (k->default_value && k->default_value[0]) {
        fr_error e;
        fr_error_clear(&e);
        fr_slot tmp;
        if (fr_vehicle_parse_value(k, k->default_value, &tmp, &e) != FR_OK)
            return FR_ERR_INPUT; /* a bad default is a bug in the key table (tested) */
        tmp.unit = NULL;         /* a default has no unit "as written" */
        *s = tmp;
    } else if (k->info.type == FR_KEY_TEXT || k->info.type == FR_KEY_CHOICE) {
        s->text = fr_str_dup("");
        if (!s->text)
            return FR_ERR_NOMEM;
    }
    return FR_OK;
}

fr_status fr_slot_set_si_default(const fr_key_def *k, fr_slot *s)
{
    fr_error e;
    fr_error_clear(&e);
    fr_slot tmp;
    if (fr_vehicle_parse_value(k, k->si_default_value, &tmp, &e) != FR_OK)
        return FR_ERR_INPUT; /* a bad default is a bug in the key table (tested) */
    tmp.unit = NULL;
    fr_slot_clear(s);
    *s = tmp;
    return FR_OK;
}
