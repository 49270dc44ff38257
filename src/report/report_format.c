/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numbers with units for the report's text and tables, through the presentation-units layer
 * (flatride/display_units.h): one display unit per quantity kind in the vehicle's system. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"
#include "report_private.h"

void rp_fmt(double value, int sig, char *buf, size_t n)
{
    fr_fmt_sig(value, sig, buf, n);
}

/* "lb*s^2/in" -> "lb·s²/in" for reading (UTF-8). */
void rp_pretty_units(const char *in, char *out, size_t n)
{
    size_t w = 0;
    for (const char *p = in; *p && w + 4 < n; p++) {
        if (p[0] == '^' && p[1] == '2') {
            memcpy(out + w, "\xc2\xb2", 2);
            w += 2;
            p++;
        } else if (p[0] == '^' && p[1] == '3') {
            memcpy(out + w, "\xc2\xb3", 2);
            w += 2;
            p++;
        } else if (p[0] == '*') {
            memcpy(out + w, "\xc2\xb7", 2);
            w += 2;
        } else {
            out[w++] = *p;
        }
    }
    out[w] = '\0';
}

void rp_fmt_scaled(const fr_vehicle *v, int kind, fr_display_scale scale, double si, int sig,
                   char *buf, size_t n)
{
    const fr_display_unit *u = fr_display_unit_of(fr_vehicle_unit_system(v), kind, scale);
    if (!u) {
        fr_fmt_sig(si, sig, buf, n);
        return;
    }
    fr_display_format(u, si, sig, buf, n);
}

void rp_fmt_si(const fr_vehicle *v, fr_unit_kind kind, double si, int sig, char *buf, size_t n)
{
    /* A length alone is its own group: body scale from a metre up. */
    fr_display_scale scale = kind == FR_KIND_LENGTH ? fr_display_scale_for(si) : FR_SCALE_PART;
    rp_fmt_scaled(v, (int)kind, scale, si, sig, buf, n);
}

const char *rp_unit_text(const fr_vehicle *v, int kind, fr_display_scale scale)
{
    const fr_display_unit *u = fr_display_unit_of(fr_vehicle_unit_system(v), kind, scale);
    return u ? u->text : "";
}

void rp_fmt_scalar(const fr_vehicle *v, double si, const fr_quantity *q, char *buf, size_t n)
{
    int kind = fr_display_kind_of(q);
    if (kind >= 0) {
        fr_display_scale scale = kind == FR_KIND_LENGTH ? fr_display_scale_for(si) : FR_SCALE_PART;
        rp_fmt_scaled(v, kind, scale, si, 4, buf, n);
        return;
    }
    char num[64], u[64];
    fr_fmt_sig(si, 4, num, sizeof num);
    if (!q || q->kind == FR_QK_NUMBER) {
        snprintf(buf, n, "%s", num);
        return;
    }
    rp_pretty_units(q->si_unit, u, sizeof u);
    snprintf(buf, n, "%s %s", num, u);
}

/* A first word of four or more lower-case letters, or "the", is an ordinary word; anything shorter or
 * with capitals, digits or symbols ("k", "ds", "fn", "kt/ks", "l/V", "ct") is a symbol and keeps
 * its case. */
static bool ordinary_word(const char *text)
{
    size_t n = 0;
    for (const char *p = text; *p && *p != ' '; p++, n++) {
        if ((*p == ',' || *p == ':' || *p == ';') && (p[1] == ' ' || !p[1]))
            break; /* "road, axle and body gains" */
        if (!((*p >= 'a' && *p <= 'z') || *p == '-'))
            return false;
    }
    return n >= 4 || (n == 3 && strncmp(text, "the", 3) == 0);
}

void rp_sentence(const char *text, char *buf, size_t n)
{
    snprintf(buf, n, "%s", text ? text : "");
    if (ordinary_word(buf))
        buf[0] = (char)(buf[0] - 'a' + 'A');
}

void rp_lower_first(char *text)
{
    /* "Road contact ..." -> "road contact ..."; names ("Olley's", "ISO") and symbols stay. */
    if (!(text[0] >= 'A' && text[0] <= 'Z'))
        return;
    size_t n = 0;
    for (const char *p = text + 1; *p && *p != ' '; p++, n++)
        if (!(*p >= 'a' && *p <= 'z'))
            return;
    if (n >= 3 && strncmp(text, "Olley", 5) != 0 && strncmp(text, "Gillespie", 9) != 0)
        text[0] = (char)(text[0] - 'A' + 'a');
}

/* Pitch-plane lengths and accelerations at body scale (ft, ft/s²; m, m/s²). */
void rp_fmt_long(const fr_vehicle *v, fr_unit_kind kind, double si, char *buf, size_t n)
{
    rp_fmt_scaled(v, (int)kind, FR_SCALE_BODY, si, 4, buf, n);
}

/* Greek and operator names as the reader writes them: "lambda" -> λ, "2pi" -> 2π, "omega"
 * -> ω, "zeta" -> ζ, "mu" alone -> μ (UTF-8). */
static bool word_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

void rp_pretty_symbols(const char *in, char *out, size_t n)
{
    /* Longer spellings first; `word`: only where the spelling is a word of its own ("pi" but
     * not "pitch", "mu" but not "mus"). */
    static const struct {
        const char *ascii, *utf8;
        bool word;
    } k_sym[] = {
        {"lambda", "\xce\xbb", false}, {"omega", "\xcf\x89", false},
        {"zeta", "\xce\xb6", false},   {"theta", "\xce\xb8", false},
        {"alpha", "\xce\xb1", false},  {"2pi", "2\xcf\x80", false},
        {"sqrt(", "\xe2\x88\x9a(", false},
        {"^-w", "\xe2\x81\xbb\xca\xb7", false}, /* Gd ~ n^-w */
        {"w^2", "\xcf\x89\xc2\xb2", true},        /* the angular frequency squared */
        {"^2", "\xc2\xb2", false},                   {"^3", "\xc2\xb3", false},
        {"pi", "\xcf\x80", true},                    {"mu", "\xce\xbc", true},
        {"l_min", "l\xe2\x82\x98\xe1\xb5\xa2\xe2\x82\x99", true},  /* l with "min" below */
        {"d_max", "d\xe2\x82\x98\xe2\x82\x90\xe2\x82\x93", true},  /* d with "max" below */
    };
    size_t w = 0;
    const char *start = in ? in : "";
    for (const char *p = start; *p && w + 4 < n;) {
        bool done = false;
        for (size_t k = 0; k < sizeof k_sym / sizeof k_sym[0] && !done; k++) {
            size_t l = strlen(k_sym[k].ascii);
            if (strncmp(p, k_sym[k].ascii, l) != 0)
                continue;
            if (k_sym[k].word && ((p > start && word_char(p[-1])) || word_char(p[l])))
                continue;
            size_t u = strlen(k_sym[k].utf8);
            if (w + u + 1 >= n)
                break;
            memcpy(out + w, k_sym[k].utf8, u);
            w += u;
            p += l;
            done = true;
        }
        if (!done)
            out[w++] = *p++;
    }
    out[w] = '\0';
}

void rp_para_html(const char *text, fr_strbuf *out)
{
    bool math = false;
    const char *run = text ? text : "", *p = run;
    for (; *p; p++) {
        if (*p != RP_MATH_OPEN[0] && *p != RP_MATH_CLOSE[0])
            continue;
        /* a run of text is escaped; a run of markup between the markers is copied */
        if (math)
            fr_strbuf_append_n(out, run, (size_t)(p - run));
        else
            fr_strbuf_append_html_n(out, run, (size_t)(p - run));
        math = *p == RP_MATH_OPEN[0];
        run = p + 1;
    }
    if (math)
        fr_strbuf_append_n(out, run, (size_t)(p - run));
    else
        fr_strbuf_append_html_n(out, run, (size_t)(p - run));
}
