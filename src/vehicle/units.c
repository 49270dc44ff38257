/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The unit table and "value unit" parsing (flatride/units.h). */
#include "flatride/units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Derived factors, written as products of the exact definitions so that the table is the
 * definition and not a rounded copy. */
#define LBF_N FR_LBF_N
#define KGF_N FR_G_M_PER_S2
#define PI_ 3.14159265358979323846

static const fr_unit k_units[] = {
    /* ratio */
    {"", FR_KIND_RATIO, 1.0, "1|-|ratio"},
    {"percent", FR_KIND_RATIO, 0.01, "%|pct"},
    /* mass */
    {"kg", FR_KIND_MASS, 1.0, NULL},
    {"g", FR_KIND_MASS, 1e-3, "gram|grams"},
    {"t", FR_KIND_MASS, 1e3, "tonne"},
    {"lb", FR_KIND_MASS, FR_LB_KG, "lbs|lbm|pound|pounds"},
    {"slug", FR_KIND_MASS, LBF_N / FR_FT_M, "slugs|lb*s^2/ft|lbf*s^2/ft"},
    {"lb*s^2/in", FR_KIND_MASS, LBF_N / FR_IN_M, "lbf*s^2/in"},
    /* force */
    {"N", FR_KIND_FORCE, 1.0, "newton|newtons"},
    {"kN", FR_KIND_FORCE, 1e3, NULL},
    {"lbf", FR_KIND_FORCE, LBF_N, NULL},
    {"kgf", FR_KIND_FORCE, KGF_N, NULL},
    /* length */
    {"m", FR_KIND_LENGTH, 1.0, "metre|metres|meter|meters"},
    {"cm", FR_KIND_LENGTH, 1e-2, NULL},
    {"mm", FR_KIND_LENGTH, 1e-3, NULL},
    {"km", FR_KIND_LENGTH, 1e3, NULL},
    {"in", FR_KIND_LENGTH, FR_IN_M, "inch|inches"},
    {"ft", FR_KIND_LENGTH, FR_FT_M, "foot|feet"},
    {"mi", FR_KIND_LENGTH, 1609.344, "mile|miles"},
    /* time */
    {"s", FR_KIND_TIME, 1.0, "sec|second|seconds"},
    {"ms", FR_KIND_TIME, 1e-3, NULL},
    {"min", FR_KIND_TIME, 60.0, NULL},
    /* speed */
    {"m/s", FR_KIND_SPEED, 1.0, NULL},
    {"km/h", FR_KIND_SPEED, 1e3 / 3600.0, "kph|kmh"},
    {"mph", FR_KIND_SPEED, 1609.344 / 3600.0, "mi/h"},
    {"ft/s", FR_KIND_SPEED, FR_FT_M, "fps"},
    {"in/s", FR_KIND_SPEED, FR_IN_M, NULL},
    /* acceleration */
    {"m/s^2", FR_KIND_ACCEL, 1.0, NULL},
    {"ft/s^2", FR_KIND_ACCEL, FR_FT_M, NULL},
    {"in/s^2", FR_KIND_ACCEL, FR_IN_M, NULL},
    {"gn", FR_KIND_ACCEL, FR_G_M_PER_S2, "g0"},
    /* frequency */
    {"Hz", FR_KIND_FREQUENCY, 1.0, "cps|1/s"},
    {"cpm", FR_KIND_FREQUENCY, 1.0 / 60.0, "rpm|1/min"},
    {"rad/s", FR_KIND_FREQUENCY, 1.0 / (2.0 * PI_), NULL},
    /* stiffness */
    {"N/m", FR_KIND_STIFFNESS, 1.0, NULL},
    {"N/mm", FR_KIND_STIFFNESS, 1e3, NULL},
    {"kN/m", FR_KIND_STIFFNESS, 1e3, NULL},
    {"lb/in", FR_KIND_STIFFNESS, LBF_N / FR_IN_M, "lbf/in"},
    {"lb/ft", FR_KIND_STIFFNESS, LBF_N / FR_FT_M, "lbf/ft"},
    {"kgf/cm", FR_KIND_STIFFNESS, KGF_N / 1e-2, NULL},
    {"kgf/mm", FR_KIND_STIFFNESS, KGF_N / 1e-3, NULL},
    /* damping */
    {"N*s/m", FR_KIND_DAMPING, 1.0, "Ns/m"},
    {"N*s/mm", FR_KIND_DAMPING, 1e3, "Ns/mm"},
    {"kN*s/m", FR_KIND_DAMPING, 1e3, "kNs/m"},
    {"lb*s/in", FR_KIND_DAMPING, LBF_N / FR_IN_M, "lbf*s/in"},
    {"lb*s/ft", FR_KIND_DAMPING, LBF_N / FR_FT_M, "lbf*s/ft"},
    /* inertia */
    {"kg*m^2", FR_KIND_INERTIA, 1.0, NULL},
    {"slug*ft^2", FR_KIND_INERTIA, LBF_N / FR_FT_M * FR_FT_M * FR_FT_M, NULL},
    {"lb*ft*s^2", FR_KIND_INERTIA, LBF_N * FR_FT_M, "lbf*ft*s^2|ft*lb*s^2|lb*s^2*ft"},
    {"lb*in*s^2", FR_KIND_INERTIA, LBF_N * FR_IN_M, "lbf*in*s^2|in*lb*s^2|lb*s^2*in"},
    {"lb*ft^2", FR_KIND_INERTIA, FR_LB_KG * FR_FT_M * FR_FT_M, "lbm*ft^2"},
    {"lb*in^2", FR_KIND_INERTIA, FR_LB_KG * FR_IN_M * FR_IN_M, "lbm*in^2"},
    /* angle */
    {"rad", FR_KIND_ANGLE, 1.0, NULL},
    {"deg", FR_KIND_ANGLE, PI_ / 180.0, "degree|degrees"},
    /* wavenumber */
    {"cycle/m", FR_KIND_WAVENUMBER, 1.0, "cycles/m|c/m|1/m"},
    {"cycle/ft", FR_KIND_WAVENUMBER, 1.0 / FR_FT_M, "cycles/ft|c/ft|1/ft"},
};

#define UNIT_COUNT (sizeof k_units / sizeof k_units[0])

size_t fr_unit_count(void)
{
    return UNIT_COUNT;
}

const fr_unit *fr_unit_at(size_t i)
{
    return i < UNIT_COUNT ? &k_units[i] : NULL;
}

enum { CANON_MAX = 64 };

/* Canonical spelling for comparison: ASCII lower case, "²" -> "^2", separators (space, '-',
 * '.', '*', U+00B7) -> one '*' between letters only, "sec" -> "s". false if too long. */
static bool canonical(const char *in, char *out, size_t out_size)
{
    size_t n = 0;
    bool pending_sep = false;
    for (const unsigned char *p = (const unsigned char *)in; *p; p++) {
        const char *emit = NULL;
        char one[2] = {0, 0};
        if (p[0] == 0xC2 && p[1] == 0xB2) { /* ² */
            emit = "^2";
            p++;
        } else if (p[0] == 0xC2 && p[1] == 0xB7) { /* · */
            pending_sep = n > 0;
            p++;
            continue;
        } else if (*p == ' ' || *p == '\t' || *p == '-' || *p == '.' || *p == '*') {
            pending_sep = n > 0;
            continue;
        } else {
            one[0] = (char)tolower(*p);
            emit = one;
        }
        if (pending_sep && emit[0] != '/' && emit[0] != '^' && out[n - 1] != '/') {
            if (n + 1 >= out_size)
                return false;
            out[n++] = '*';
        }
        pending_sep = false;
        size_t len = strlen(emit);
        if (n + len >= out_size)
            return false;
        memcpy(out + n, emit, len);
        n += len;
    }
    out[n] = '\0';
    /* "sec" as a whole token -> "s" (lb-sec^2/in) */
    for (char *s = strstr(out, "sec"); s; s = strstr(s + 1, "sec")) {
        bool left = s == out || !isalpha((unsigned char)s[-1]);
        bool right = !isalpha((unsigned char)s[3]);
        if (left && right)
            memmove(s + 1, s + 3, strlen(s + 3) + 1);
    }
    return true;
}

static bool spelling_matches(const char *spelling, const char *canon_in)
{
    char c[CANON_MAX];
    return canonical(spelling, c, sizeof c) && strcmp(c, canon_in) == 0;
}

/* A spelling written exactly as the table has it (every default value, most files): no
 * canonical forms needed. The same unit as the canonical search finds, because no two units
 * share a canonical spelling (tested). */
static const fr_unit *find_exact(const char *spelling)
{
    size_t n = strlen(spelling);
    for (size_t i = 0; i < UNIT_COUNT; i++) {
        const fr_unit *u = &k_units[i];
        if (strcmp(u->name, spelling) == 0)
            return u;
        for (const char *a = u->aliases; a && *a;) {
            const char *bar = strchr(a, '|');
            size_t len = bar ? (size_t)(bar - a) : strlen(a);
            if (len == n && memcmp(a, spelling, n) == 0)
                return u;
            a += len + (bar ? 1 : 0);
        }
    }
    return NULL;
}

const fr_unit *fr_unit_find(const char *spelling)
{
    char c[CANON_MAX];
    if (!spelling)
        return NULL;
    const fr_unit *exact = find_exact(spelling);
    if (exact)
        return exact;
    if (!canonical(spelling, c, sizeof c))
        return NULL;
    for (size_t i = 0; i < UNIT_COUNT; i++) {
        const fr_unit *u = &k_units[i];
        if (spelling_matches(u->name, c))
            return u;
        if (!u->aliases)
            continue;
        const char *a = u->aliases;
        while (*a) {
            const char *bar = strchr(a, '|');
            size_t len = bar ? (size_t)(bar - a) : strlen(a);
            char alias[CANON_MAX];
            if (len < sizeof alias) {
                memcpy(alias, a, len);
                alias[len] = '\0';
                if (spelling_matches(alias, c))
                    return u;
            }
            a += len + (bar ? 1 : 0);
        }
    }
    return NULL;
}

static const struct {
    const char *name, *examples, *si;
} k_kinds[FR_KIND_COUNT_] = {
    [FR_KIND_RATIO] = {"ratio", "a bare number or percent", ""},
    [FR_KIND_MASS] = {"mass", "lb, kg, lb*s^2/in, slug", "kg"},
    [FR_KIND_FORCE] = {"force", "lbf, N", "N"},
    [FR_KIND_LENGTH] = {"length", "in, ft, mm, m", "m"},
    [FR_KIND_TIME] = {"time", "s, ms", "s"},
    [FR_KIND_SPEED] = {"speed", "mph, km/h, m/s", "m/s"},
    [FR_KIND_ACCEL] = {"acceleration", "m/s^2, ft/s^2, gn", "m/s^2"},
    [FR_KIND_FREQUENCY] = {"frequency", "Hz, cpm, rad/s", "Hz"},
    [FR_KIND_STIFFNESS] = {"stiffness", "lb/in, N/m", "N/m"},
    [FR_KIND_DAMPING] = {"damping coefficient", "lb*s/in, N*s/m", "N*s/m"},
    [FR_KIND_INERTIA] = {"moment of inertia", "lb*ft*s^2, slug*ft^2, kg*m^2", "kg*m^2"},
    [FR_KIND_ANGLE] = {"angle", "deg, rad", "rad"},
    [FR_KIND_WAVENUMBER] = {"wavenumber", "cycle/ft, cycle/m", "cycle/m"},
};

const char *fr_unit_kind_name(fr_unit_kind kind)
{
    return (unsigned)kind < FR_KIND_COUNT_ ? k_kinds[kind].name : "?";
}

const char *fr_unit_kind_examples(fr_unit_kind kind)
{
    return (unsigned)kind < FR_KIND_COUNT_ ? k_kinds[kind].examples : "";
}

const char *fr_unit_kind_si(fr_unit_kind kind)
{
    return (unsigned)kind < FR_KIND_COUNT_ ? k_kinds[kind].si : "";
}

double fr_unit_to_si(const fr_unit *unit, double value)
{
    return value * unit->to_si;
}

double fr_unit_from_si(const fr_unit *unit, double si_value)
{
    return si_value / unit->to_si;
}

bool fr_unit_to_si_as(const fr_unit *unit, fr_unit_kind want, double value, double *si_out)
{
    if (!unit)
        return false;
    if (unit->kind == want) {
        *si_out = value * unit->to_si;
        return true;
    }
    if (want == FR_KIND_MASS && unit->kind == FR_KIND_FORCE) {
        *si_out = value * unit->to_si / FR_G_M_PER_S2;
        return true;
    }
    if (want == FR_KIND_FORCE && unit->kind == FR_KIND_MASS) {
        *si_out = value * unit->to_si * FR_G_M_PER_S2;
        return true;
    }
    return false;
}

bool fr_unit_from_si_as(const fr_unit *unit, fr_unit_kind have, double si_value,
                        double *value_out)
{
    if (!unit)
        return false;
    if (unit->kind == have) {
        *value_out = si_value / unit->to_si;
        return true;
    }
    if (have == FR_KIND_MASS && unit->kind == FR_KIND_FORCE) {
        *value_out = si_value * FR_G_M_PER_S2 / unit->to_si;
        return true;
    }
    if (have == FR_KIND_FORCE && unit->kind == FR_KIND_MASS) {
        *value_out = si_value / FR_G_M_PER_S2 / unit->to_si;
        return true;
    }
    return false;
}

static const char *skip_space(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* Locale-free strtod: flatride never calls setlocale, so the C locale's '.' applies; we still
 * accept only [+-]digits[.digits][e[+-]digits] so that "0x1p3", "inf" and "nan" are refused
 * with a clear message instead of being read. */
static bool scan_number(const char *s, double *value, const char **end, bool *nonfinite_word)
{
    const char *p = s;
    *nonfinite_word = false;
    if (*p == '+' || *p == '-')
        p++;
    const char *digits = p;
    while (isdigit((unsigned char)*p))
        p++;
    size_t int_digits = (size_t)(p - digits);
    size_t frac_digits = 0;
    if (*p == '.') {
        p++;
        const char *f = p;
        while (isdigit((unsigned char)*p))
            p++;
        frac_digits = (size_t)(p - f);
    }
    if (int_digits + frac_digits == 0) {
        const char *w = digits;
        if (strncasecmp(w, "nan", 3) == 0 || strncasecmp(w, "inf", 3) == 0)
            *nonfinite_word = true;
        return false;
    }
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        if (*q == '+' || *q == '-')
            q++;
        if (isdigit((unsigned char)*q)) {
            while (isdigit((unsigned char)*q))
                q++;
            p = q;
        }
    }
    char tmp[128];
    size_t len = (size_t)(p - s);
    if (len >= sizeof tmp)
        return false;
    memcpy(tmp, s, len);
    tmp[len] = '\0';
    errno = 0;
    *value = strtod(tmp, NULL);
    *end = p;
    return true;
}

bool fr_number_scan(const char *s, double *value, const char **end)
{
    bool word;
    return scan_number(s, value, end, &word);
}

fr_status fr_quantity_parse(const char *text, fr_unit_kind want, double *si_out,
                            const fr_unit **unit_out, fr_error *err)
{
    const char *s = skip_space(text ? text : "");
    if (*s == '\0')
        return fr_error_set(err, FR_ERR_INPUT, "has no value (needs a %s, e.g. %s)",
                            fr_unit_kind_name(want), fr_unit_kind_examples(want));
    double value = 0.0;
    const char *end = NULL;
    bool word = false;
    if (!scan_number(s, &value, &end, &word)) {
        if (word)
            return fr_error_set(err, FR_ERR_INPUT, "is not finite: '%.40s'", s);
        return fr_error_set(err, FR_ERR_INPUT, "is not a number: '%.40s'", s);
    }
    if (!isfinite(value))
        return fr_error_set(err, FR_ERR_INPUT, "is out of range (overflow): '%.40s'", s);
    if (errno == ERANGE && value != 0.0 && fabs(value) < 1e-300)
        value = 0.0; /* underflow: a denormal reads as 0, not as an error */
    const char *unit_text = skip_space(end);
    /* trailing blanks */
    char ubuf[CANON_MAX];
    size_t ulen = strlen(unit_text);
    while (ulen > 0 && (unit_text[ulen - 1] == ' ' || unit_text[ulen - 1] == '\t'))
        ulen--;
    if (ulen >= sizeof ubuf)
        return fr_error_set(err, FR_ERR_INPUT, "has an unknown unit '%.40s...'", unit_text);
    memcpy(ubuf, unit_text, ulen);
    ubuf[ulen] = '\0';
    if (ulen == 0 && want != FR_KIND_RATIO)
        return fr_error_set(err, FR_ERR_INPUT, "has no unit (needs a %s, e.g. %s)",
                            fr_unit_kind_name(want), fr_unit_kind_examples(want));
    if (ulen > 1 && ubuf[0] == ',' && isdigit((unsigned char)ubuf[1]))
        return fr_error_set(err, FR_ERR_INPUT,
                            "is not a number: '%.40s' (the decimal separator is '.')", s);
    if (ulen > 0 && (isdigit((unsigned char)ubuf[0]) || ubuf[0] == '.' || ubuf[0] == ','))
        return fr_error_set(err, FR_ERR_INPUT, "is not one number: '%.40s'", s);
    const fr_unit *u = fr_unit_find(ubuf);
    if (!u)
        return fr_error_set(err, FR_ERR_INPUT, "has an unknown unit '%s' (needs a %s, e.g. %s)",
                            ubuf, fr_unit_kind_name(want), fr_unit_kind_examples(want));
    double si = 0.0;
    if (!fr_unit_to_si_as(u, want, value, &si)) {
        if (u->kind == FR_KIND_RATIO)
            return fr_error_set(err, FR_ERR_INPUT, "needs a %s (e.g. %s), got %s (ratio)",
                                fr_unit_kind_name(want), fr_unit_kind_examples(want), ubuf);
        return fr_error_set(err, FR_ERR_INPUT, "needs a %s (e.g. %s), got %s (%s)",
                            fr_unit_kind_name(want), fr_unit_kind_examples(want), ubuf,
                            fr_unit_kind_name(u->kind));
    }
    if (!isfinite(si))
        return fr_error_set(err, FR_ERR_INPUT, "is out of range (overflow): '%.40s'", s);
    *si_out = si;
    if (unit_out)
        *unit_out = u;
    return FR_OK;
}

bool fr_unit_is_imperial(const fr_unit *u)
{
    /* a unit is imperial when one of its factors is (lb*s^2/in, ft/s, cycle/ft) */
    static const char *const words[] = {"lb", "lbf", "slug", "in", "ft", "mph", "mi", NULL};
    char buf[32];
    snprintf(buf, sizeof buf, "%s", u->name);
    char *save = NULL;
    for (char *tok = strtok_r(buf, "*/^0123456789", &save); tok;
         tok = strtok_r(NULL, "*/^0123456789", &save))
        for (int i = 0; words[i]; i++)
            if (strcmp(tok, words[i]) == 0)
                return true;
    return false;
}

const char *fr_unit_system_name(fr_unit_system system)
{
    return system == FR_UNITS_IMPERIAL ? "imperial" : "si";
}

bool fr_unit_system_parse(const char *text, fr_unit_system *out)
{
    if (strcasecmp(text, "imperial") == 0 || strcasecmp(text, "us") == 0) {
        *out = FR_UNITS_IMPERIAL;
        return true;
    }
    if (strcasecmp(text, "si") == 0 || strcasecmp(text, "metric") == 0) {
        *out = FR_UNITS_SI;
        return true;
    }
    return false;
}
