/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading one sweep axis: KEY=FROM..TO[unit][:N|/STEP][unit] or KEY=A,B,C[unit]. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_private.h"

static void trim_copy(const char *in, size_t n, char *out, size_t out_size)
{
    while (n > 0 && isspace((unsigned char)*in))
        in++, n--;
    while (n > 0 && isspace((unsigned char)in[n - 1]))
        n--;
    if (n >= out_size)
        n = out_size - 1;
    memcpy(out, in, n);
    out[n] = '\0';
}

/* A number at *p (leading blanks skipped), written as --set reads numbers (no hex, no
 * "inf"); advances *p. */
static bool read_number(const char **p, double *out)
{
    const char *q = *p, *end = NULL;
    while (isspace((unsigned char)*q))
        q++;
    double v;
    if (!fr_number_scan(q, &v, &end) || !isfinite(v))
        return false;
    if ((*end == 'x' || *end == 'X') && isxdigit((unsigned char)end[1]))
        return false; /* "0x10": --set refuses hex, so a sweep does too */
    *p = end;
    *out = v;
    return true;
}

/* Unit text as a spec may carry it: empty, or a word that cannot be the rest of a number, a
 * count or another range ("kN/m", not ".40", ":21" or ",60"). */
static bool unit_text_ok(const char *u)
{
    if (!u[0])
        return true;
    if (isdigit((unsigned char)u[0]) || strchr(".+-/", u[0]))
        return false;
    return !strpbrk(u, ":,");
}

/* The whole of text is one number. */
static bool whole_number(const char *text, double *out)
{
    const char *p = text;
    if (!read_number(&p, out))
        return false;
    while (isspace((unsigned char)*p))
        p++;
    return *p == '\0';
}

/* "more than 10000000 points": the limit in a message. */
static const char *over_limit(const char *what, char *buf, size_t size)
{
    snprintf(buf, size, "%s more than %d %s", what, FR_SWEEP_MAX_POINTS,
             strcmp(what, "a list of") == 0 ? "values" : "points");
    return buf;
}

static fr_status usage(fr_error *err, const char *spec, const char *what)
{
    return fr_error_set(err, FR_ERR_USAGE,
                        "sweep '%s': %s (write KEY=FROM..TO[unit][:N|/STEP] or KEY=A,B,C[unit])",
                        spec, what);
}

/* Unit text u1 (after FROM) and u2 (after TO or the count): the unit goes after TO, or the
 * same unit on both ends. A unit after FROM alone is refused, as in a list, where the unit
 * goes once after the last value: "20kN/m..40" could mean 40 N/m as well. */
static fr_status pick_unit(const char *spec, const char *u1, const char *u2, char *out,
                           size_t out_size, fr_error *err)
{
    if (!unit_text_ok(u1) || !unit_text_ok(u2)) {
        char what[96];
        snprintf(what, sizeof what, "'%.40s' is not a unit", unit_text_ok(u1) ? u2 : u1);
        return usage(err, spec, what);
    }
    if (u1[0] && u2[0] && strcmp(u1, u2) != 0)
        return usage(err, spec, "two different units");
    if (u1[0] && !u2[0])
        return usage(err, spec, "the unit goes after TO (or the same unit after FROM and TO)");
    snprintf(out, out_size, "%s", u1[0] ? u1 : u2);
    return FR_OK;
}

/* FROM..TO with its count or step; fills values (in the spec's unit) and the unit text. */
static fr_status parse_range(const char *spec, const char *text, const char *dots,
                             fr_sweep_axis *ax, fr_error *err)
{
    char left[64], u1[32], u2[32], tail[64], limit[64];
    trim_copy(text, (size_t)(dots - text), left, sizeof left);
    const char *p = left;
    double from, to;
    if (!read_number(&p, &from))
        return usage(err, spec, "FROM is not a number");
    trim_copy(p, strlen(p), u1, sizeof u1);
    p = dots + 2;
    if (*p == '.')
        return usage(err, spec, "FROM and TO are separated by exactly two dots");
    if (!read_number(&p, &to))
        return usage(err, spec, "TO is not a number");
    trim_copy(p, strlen(p), tail, sizeof tail);

    /* tail: [unit][:N|/STEP][unit]. A count or step right after TO, or at the very end. */
    long count = 0;
    double step = 0;
    u2[0] = '\0';
    char *sep = NULL;
    if (tail[0] == ':' || (tail[0] == '/' && (isdigit((unsigned char)tail[1]) || tail[1] == '.'))) {
        sep = tail;
    } else {
        char *colon = strrchr(tail, ':');
        char *slash = strrchr(tail, '/');
        double dummy;
        if (colon)
            sep = colon;
        else if (slash && whole_number(slash + 1, &dummy))
            sep = slash;
    }
    if (sep) {
        char kind = *sep;
        const char *q = sep + 1;
        double num;
        if (!read_number(&q, &num))
            return usage(err, spec, kind == ':' ? "N is not a number" : "STEP is not a number");
        char after[32];
        trim_copy(q, strlen(q), after, sizeof after);
        char before[32];
        trim_copy(tail, (size_t)(sep - tail), before, sizeof before);
        if (before[0] && after[0])
            return usage(err, spec, "a unit on both sides of the count");
        snprintf(u2, sizeof u2, "%s", before[0] ? before : after);
        if (kind == ':') {
            if (num > FR_SWEEP_MAX_POINTS)
                return usage(err, spec, over_limit("N is", limit, sizeof limit));
            if (num != floor(num) || num < 2)
                return usage(err, spec, "N must be a whole number of points, at least 2");
            count = (long)num;
        } else {
            if (!(num > 0))
                return usage(err, spec, "STEP must be positive");
            step = num;
        }
    } else {
        if (strlen(tail) >= sizeof u2)
            return usage(err, spec, "unknown unit");
        memcpy(u2, tail, strlen(tail) + 1);
    }
    if (pick_unit(spec, u1, u2, ax->unit_text, sizeof ax->unit_text, err) != FR_OK)
        return err->status;
    if (from == to)
        return usage(err, spec, "FROM and TO are equal");
    if (step > 0) {
        double span = fabs(to - from) / step;
        if (span + 1 > FR_SWEEP_MAX_POINTS)
            return usage(err, spec, over_limit("STEP gives", limit, sizeof limit));
        /* a step that lands on TO within rounding includes TO */
        count = (long)floor(span + 1e-9) + 1;
        if (count < 2)
            return usage(err, spec, "STEP is larger than the range");
    } else if (count == 0) {
        count = FR_SWEEP_DEFAULT_POINTS;
    }
    ax->n = (size_t)count;
    ax->values = malloc(ax->n * sizeof *ax->values);
    if (!ax->values)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    double dir = to > from ? 1.0 : -1.0;
    for (size_t i = 0; i < ax->n; i++) {
        if (step > 0)
            ax->values[i] = from + dir * step * (double)i;
        else
            ax->values[i] = i + 1 == ax->n ? to
                                            : from + (to - from) * (double)i / (double)(ax->n - 1);
    }
    return FR_OK;
}

/* A,B,C[unit]: numbers, the unit once after the last. */
static fr_status parse_list(const char *spec, const char *text, fr_sweep_axis *ax, fr_error *err)
{
    char limit[64];
    size_t n = 1;
    for (const char *c = text; *c; c++)
        n += *c == ',';
    if (n > FR_SWEEP_MAX_POINTS)
        return usage(err, spec, over_limit("a list of", limit, sizeof limit));
    ax->values = malloc(n * sizeof *ax->values);
    if (!ax->values)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    const char *p = text;
    for (size_t i = 0; i < n; i++) {
        if (!read_number(&p, &ax->values[i]))
            return usage(err, spec, "a value is not a number");
        const char *end = strchr(p, ',');
        if (!end)
            end = p + strlen(p);
        char unit[32];
        trim_copy(p, (size_t)(end - p), unit, sizeof unit);
        if (unit[0] && i + 1 < n)
            return usage(err, spec, "the unit goes once, after the last value");
        if (i + 1 == n) {
            if (!unit_text_ok(unit)) {
                char what[96];
                snprintf(what, sizeof what, "'%.40s' is not a unit", unit);
                return usage(err, spec, what);
            }
            snprintf(ax->unit_text, sizeof ax->unit_text, "%s", unit);
        }
        p = *end ? end + 1 : end;
    }
    ax->n = n;
    return FR_OK;
}

void fr_sweep_axis_free(fr_sweep_axis *ax)
{
    free(ax->values);
    free(ax->si);
    memset(ax, 0, sizeof *ax);
}

fr_status fr_sweep_parse_axis(const fr_vehicle *v, const char *spec, fr_sweep_axis *ax,
                              fr_error *err)
{
    memset(ax, 0, sizeof *ax);
    const char *eq = spec ? strchr(spec, '=') : NULL;
    if (!eq)
        return usage(err, spec ? spec : "", "expected KEY=VALUES");
    trim_copy(spec, (size_t)(eq - spec), ax->set_key, sizeof ax->set_key);
    fr_vehicle_set_target t;
    if (fr_vehicle_set_target_of(v, ax->set_key, &t, err) != FR_OK) {
        fr_error_prefix(err, "sweep");
        return err->status;
    }
    if (t.info->type != FR_KEY_NUMBER && t.info->type != FR_KEY_INTEGER)
        return fr_error_set(err, FR_ERR_USAGE,
                            "sweep: %s is not a single number (lists, text and choices do not "
                            "sweep; vary it with one --set per run)",
                            t.key);
    snprintf(ax->key, sizeof ax->key, "%s", t.key);
    ax->n_targets = t.n_keys;
    ax->kind = t.info->type == FR_KEY_INTEGER ? FR_KIND_RATIO : t.info->kind;
    ax->display_unit = t.info->type == FR_KEY_INTEGER ? NULL : t.unit;
    ax->has_vehicle_value = !isnan(t.si_value);
    ax->vehicle_si = t.si_value;

    const char *text = eq + 1;
    const char *dots = strstr(text, "..");
    fr_status st = FR_OK;
    if (dots && strstr(dots + 2, ".."))
        st = usage(err, spec, strstr(text, "...") ? "FROM and TO are separated by exactly two dots"
                                                  : "one range has one '..'");
    else if (dots && strchr(text, ','))
        st = usage(err, spec, "a range FROM..TO or a list A,B,C, not both");
    if (st == FR_OK)
        st = dots ? parse_range(spec, text, dots, ax, err) : parse_list(spec, text, ax, err);
    if (st != FR_OK) {
        fr_sweep_axis_free(ax);
        return st;
    }
    ax->si = malloc(ax->n * sizeof *ax->si);
    if (!ax->si) {
        fr_sweep_axis_free(ax);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    /* Each value as --set will read it: the first through --set's reader (the unit is
     * checked there, with --set's words), the others through the unit it found, as that
     * reader converts them (the text "%.17g unit" reads back as the same double); reading
     * the unit's text again for each of 10^6 points took seconds. */
    const fr_unit *unit = NULL;
    for (size_t i = 0; i < ax->n; i++) {
        if (t.info->type == FR_KEY_INTEGER) {
            if (ax->unit_text[0] || ax->values[i] != floor(ax->values[i])) {
                fr_error_set(err, FR_ERR_USAGE, "sweep: %s takes whole numbers without a unit",
                             ax->key);
                fr_sweep_axis_free(ax);
                return FR_ERR_USAGE;
            }
            ax->si[i] = ax->values[i];
            continue;
        }
        if (unit && !(ax->values[i] != 0 && fabs(ax->values[i]) < 1e-300)) { /* denormals: the reader's rule */
            if (fr_unit_to_si_as(unit, ax->kind, ax->values[i], &ax->si[i]) &&
                isfinite(ax->si[i]))
                continue;
            unit = NULL; /* out of range here: let the reader say so in its words */
        }
        char q[96];
        snprintf(q, sizeof q, "%.17g %s", ax->values[i], ax->unit_text);
        fr_error e = {0};
        if (fr_quantity_parse(q, ax->kind, &ax->si[i], &unit, &e) != FR_OK) {
            fr_error_set(err, FR_ERR_INPUT, "sweep: %s %s", ax->key, e.message);
            fr_sweep_axis_free(ax);
            return FR_ERR_INPUT;
        }
        ax->written_unit = unit;
    }
    return FR_OK;
}
