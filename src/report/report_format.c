/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numbers with units for the report's text and tables, in the vehicle's unit system. */
#include <math.h>
#include <stdio.h>
#include <string.h>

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

void rp_fmt_si(const fr_vehicle *v, fr_unit_kind kind, double si, int sig, char *buf, size_t n)
{
    char num[64], unit[64];
    if (!isfinite(si)) {
        snprintf(buf, n, "%s", isnan(si) ? "n/a" : "\xe2\x88\x9e"); /* U+221E infinity */
        return;
    }
    const fr_unit *u = fr_unit_display(kind, fr_vehicle_unit_system(v));
    /* The course gives long imperial lengths (wheelbase, nodes) in feet. */
    if (kind == FR_KIND_LENGTH && fr_vehicle_unit_system(v) == FR_UNITS_IMPERIAL &&
        fabs(si) >= 1.0 && fr_unit_find("ft"))
        u = fr_unit_find("ft");
    if (!u) {
        fr_fmt_sig(si, sig, num, sizeof num);
        snprintf(buf, n, "%s %s", num, fr_unit_kind_si(kind));
        return;
    }
    double value = 0;
    if (!fr_unit_from_si_as(u, kind, si, &value))
        value = fr_unit_from_si(u, si);
    fr_fmt_sig(value, sig, num, sizeof num);
    rp_pretty_units(u->name, unit, sizeof unit);
    snprintf(buf, n, unit[0] ? "%s %s" : "%s%s", num, unit);
}

bool rp_kind_of_si_unit(const char *unit, fr_unit_kind *kind)
{
    if (!unit || !unit[0] || strcmp(unit, "1") == 0)
        return false;
    for (int k = 1; k < FR_KIND_COUNT_; k++) {
        if (strcmp(unit, fr_unit_kind_si((fr_unit_kind)k)) == 0) {
            *kind = (fr_unit_kind)k;
            return true;
        }
    }
    if (strcmp(unit, "N s/m") == 0 || strcmp(unit, "Ns/m") == 0) {
        *kind = FR_KIND_DAMPING;
        return true;
    }
    return false;
}

void rp_fmt_scalar(const fr_vehicle *v, double si, const char *unit, char *buf, size_t n)
{
    fr_unit_kind kind;
    if (rp_kind_of_si_unit(unit, &kind)) {
        rp_fmt_si(v, kind, si, 4, buf, n);
        return;
    }
    char num[64], u[64];
    fr_fmt_sig(si, 4, num, sizeof num);
    if (!unit || !unit[0] || strcmp(unit, "1") == 0) {
        snprintf(buf, n, "%s", num);
        return;
    }
    rp_pretty_units(unit, u, sizeof u);
    snprintf(buf, n, "%s %s", num, u);
}

void rp_sentence(const char *text, char *buf, size_t n)
{
    snprintf(buf, n, "%s", text ? text : "");
    if (buf[0] >= 'a' && buf[0] <= 'z')
        buf[0] = (char)(buf[0] - 'a' + 'A');
}

/* Pitch-plane lengths and accelerations in the course's units: feet (imperial) or metres. */
void rp_fmt_long(const fr_vehicle *v, fr_unit_kind kind, double si, char *buf, size_t n)
{
    const char *name = kind == FR_KIND_LENGTH ? "ft" : "ft/s^2";
    const fr_unit *u = fr_unit_find(name);
    if (fr_vehicle_unit_system(v) != FR_UNITS_IMPERIAL || !u || !isfinite(si)) {
        rp_fmt_si(v, kind, si, 4, buf, n);
        return;
    }
    char num[40];
    rp_fmt(fr_unit_from_si(u, si), 4, num, sizeof num);
    snprintf(buf, n, "%s %s", num, kind == FR_KIND_LENGTH ? "ft" : "ft/s\xc2\xb2");
}
