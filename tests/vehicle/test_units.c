/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Unit table: round trips of every unit, exact conversions checked from the definitions,
 * forgiving spellings, weight/mass, and the parse errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/units.h"

static double rel(double a, double b)
{
    double m = fmax(fabs(a), fabs(b));
    return m == 0.0 ? 0.0 : fabs(a - b) / m;
}

static double parse_ok(const char *text, fr_unit_kind kind)
{
    fr_error err;
    fr_error_clear(&err);
    double si = NAN;
    fr_status st = fr_quantity_parse(text, kind, &si, NULL, &err);
    if (st != FR_OK)
        fail_msg("'%s': %s", text, err.message);
    return si;
}

static void parse_fails(const char *text, fr_unit_kind kind, const char *expect)
{
    fr_error err;
    fr_error_clear(&err);
    double si = 0.0;
    fr_status st = fr_quantity_parse(text, kind, &si, NULL, &err);
    if (st != FR_ERR_INPUT)
        fail_msg("'%s' parsed (%g) but should fail with '%s'", text, si, expect);
    if (!strstr(err.message, expect))
        fail_msg("'%s': message '%s' lacks '%s'", text, err.message, expect);
}

static void test_round_trip_every_unit(void **state)
{
    (void)state;
    const double values[] = {1.0, 0.3, 12345.678, 1e-3, 2266.5, 96.91, 1e9 / 7.0};
    assert_true(fr_unit_count() > 40);
    for (size_t i = 0; i < fr_unit_count(); i++) {
        const fr_unit *u = fr_unit_at(i);
        assert_non_null(u);
        assert_true(u->to_si > 0.0);
        for (size_t j = 0; j < sizeof values / sizeof values[0]; j++) {
            double si = fr_unit_to_si(u, values[j]);
            double back = fr_unit_from_si(u, si);
            if (rel(back, values[j]) > 1e-12)
                fail_msg("%s: %.17g -> %.17g", u->name, values[j], back);
            /* the same through the weight <-> mass route */
            fr_unit_kind other = u->kind == FR_KIND_MASS    ? FR_KIND_FORCE
                                 : u->kind == FR_KIND_FORCE ? FR_KIND_MASS
                                                            : u->kind;
            double x = 0, y = 0;
            assert_true(fr_unit_to_si_as(u, other, values[j], &x));
            assert_true(fr_unit_from_si_as(u, other, x, &y));
            if (rel(y, values[j]) > 1e-12)
                fail_msg("%s as %s: %.17g -> %.17g", u->name, fr_unit_kind_name(other), values[j], y);
        }
        /* the unit finds itself by name and by each alias */
        assert_ptr_equal(fr_unit_find(u->name), u);
        if (u->aliases) {
            char buf[128];
            strcpy(buf, u->aliases);
            for (char *a = strtok(buf, "|"); a; a = strtok(NULL, "|"))
                if (fr_unit_find(a) != u)
                    fail_msg("alias '%s' of '%s' finds another unit", a, u->name);
        }
    }
}

/* Independent routes: products of the exact definitions, written out by hand. */
static void test_exact_conversions(void **state)
{
    (void)state;
    const double lbf = 0.45359237 * 9.80665; /* N */
    struct {
        const char *text;
        fr_unit_kind kind;
        double si;
    } cases[] = {
        {"1 lb", FR_KIND_MASS, 0.45359237},
        {"1 lbf", FR_KIND_FORCE, 4.4482216152605},
        {"1 lb*s^2/in", FR_KIND_MASS, 175.126835246476},
        {"1.907 lb-s^2/in", FR_KIND_MASS, 1.907 * lbf / 0.0254},
        {"1 slug", FR_KIND_MASS, 14.5939029372064},
        {"96.91 lb-s^2/ft", FR_KIND_MASS, 96.91 * lbf / 0.3048},
        {"1 lb/in", FR_KIND_STIFFNESS, 175.126835246476},
        {"117.6 lb/in", FR_KIND_STIFFNESS, 117.6 * lbf / 0.0254},
        {"2364.0 lb/ft", FR_KIND_STIFFNESS, 2364.0 * lbf / 0.3048},
        {"1 kgf/cm", FR_KIND_STIFFNESS, 980.665},
        {"21.00 kgf/cm", FR_KIND_STIFFNESS, 21.0 * 980.665},
        {"1 N/mm", FR_KIND_STIFFNESS, 1000.0},
        {"1 lb*s/in", FR_KIND_DAMPING, 175.126835246476},
        {"1500 N*s/m", FR_KIND_DAMPING, 1500.0},
        {"1 lb*ft*s^2", FR_KIND_INERTIA, 1.3558179483314},
        {"1130.5 lb-ft-s^2", FR_KIND_INERTIA, 1130.5 * lbf * 0.3048},
        {"1 slug*ft^2", FR_KIND_INERTIA, 1.3558179483314},
        {"1000 kg*m^2", FR_KIND_INERTIA, 1000.0},
        {"1 in", FR_KIND_LENGTH, 0.0254},
        {"8.5 ft", FR_KIND_LENGTH, 2.5908},
        {"25 mm", FR_KIND_LENGTH, 0.025},
        {"3 cm", FR_KIND_LENGTH, 0.03},
        {"1 mph", FR_KIND_SPEED, 0.44704},
        {"66.5 mph", FR_KIND_SPEED, 66.5 * 0.44704},
        {"36 km/h", FR_KIND_SPEED, 10.0},
        {"1 ft/s", FR_KIND_SPEED, 0.3048},
        {"3 m/s", FR_KIND_SPEED, 3.0},
        {"60 cpm", FR_KIND_FREQUENCY, 1.0},
        {"86.04 cpm", FR_KIND_FREQUENCY, 86.04 / 60.0},
        {"6.283185307179586 rad/s", FR_KIND_FREQUENCY, 1.0},
        {"1.2 Hz", FR_KIND_FREQUENCY, 1.2},
        {"180 deg", FR_KIND_ANGLE, 3.14159265358979323846},
        {"1 rad", FR_KIND_ANGLE, 1.0},
        {"25 percent", FR_KIND_RATIO, 0.25},
        {"25 %", FR_KIND_RATIO, 0.25},
        {"0.3", FR_KIND_RATIO, 0.3},
        {"500 g", FR_KIND_MASS, 0.5},
        {"656 kg", FR_KIND_MASS, 656.0},
        {"0.05 cycle/ft", FR_KIND_WAVENUMBER, 0.05 / 0.3048},
        {"3 s", FR_KIND_TIME, 3.0},
        /* weight given where a mass is wanted, and the reverse */
        {"3118 lb", FR_KIND_MASS, 3118 * 0.45359237},
        {"3118 lbf", FR_KIND_MASS, 3118 * 0.45359237},
        {"8100 N", FR_KIND_MASS, 8100 / 9.80665},
        {"920 lb", FR_KIND_FORCE, 920 * lbf},
        {"1 kg", FR_KIND_FORCE, 9.80665},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double si = parse_ok(cases[i].text, cases[i].kind);
        if (rel(si, cases[i].si) > 1e-12)
            fail_msg("%s: %.17g, expected %.17g", cases[i].text, si, cases[i].si);
    }
    /* the course's own conversions (slide 10): 1.907 lb-sec2/in = 736.35 lb = 333.95 kg; the
     * slide rounds g (standard g gives 736.28 lb, 333.97 kg) */
    double ms = parse_ok("1.907 lb-s^2/in", FR_KIND_MASS);
    assert_true(fabs(ms - 333.967) < 0.001);
    assert_true(fabs(ms / 0.45359237 - 736.35) < 0.1);
    assert_true(fabs(ms / 0.45359237 - 1.907 * 386.08858) < 1e-3);
    /* slide 97: 96.91 lb-sec2/ft is about 3118 lb */
    double jag = parse_ok("96.91 lb-s^2/ft", FR_KIND_MASS);
    assert_true(rel(jag, parse_ok("3118 lb", FR_KIND_MASS)) < 1e-4);
}

static void test_spellings(void **state)
{
    (void)state;
    const char *same[][2] = {
        {"lb-s^2/in", "lb*s^2/in"}, {"lb s^2/in", "lb*s^2/in"},   {"lbf-sec^2/in", "lb*s^2/in"},
        {"lb\xc2\xb7s\xc2\xb2/in", "lb*s^2/in"},                  {"LB/IN", "lb/in"},
        {"Ns/m", "N*s/m"},          {"N-s/m", "N*s/m"},           {"N s/m", "N*s/m"},
        {"lb-ft-s^2", "lb*ft*s^2"}, {"lb-ft-sec^2", "lb*ft*s^2"}, {"lbf ft s^2", "lb*ft*s^2"},
        {"kg m^2", "kg*m^2"},       {"kg\xc2\xb7m\xc2\xb2", "kg*m^2"}, {"KM/H", "km/h"},
        {"kph", "km/h"},            {"cps", "Hz"},                {"hz", "Hz"},
        {"lbs", "lb"},              {"inches", "in"},             {"feet", "ft"},
        {"lb-sec/in", "lb*s/in"},   {"%", "percent"},             {"degrees", "deg"},
    };
    for (size_t i = 0; i < sizeof same / sizeof same[0]; i++) {
        const fr_unit *a = fr_unit_find(same[i][0]), *b = fr_unit_find(same[i][1]);
        if (!a || a != b)
            fail_msg("'%s' should read as '%s'", same[i][0], same[i][1]);
    }
    assert_null(fr_unit_find("furlong"));
    assert_null(fr_unit_find("lb/s^3"));
    /* "ms" is the millisecond, "m*s" is not a unit */
    assert_int_equal(fr_unit_find("ms")->kind, FR_KIND_TIME);
    assert_null(fr_unit_find("m*s"));
    /* the number and unit may touch */
    assert_true(rel(parse_ok("12in", FR_KIND_LENGTH), 0.3048) < 1e-15);
    assert_true(rel(parse_ok("  -1.5e2 mm  ", FR_KIND_LENGTH), -0.15) < 1e-15);
}

/* Every spelling of the table finds its own unit, both written exactly (the fast path) and in
 * capitals (the canonical search): no two units share a canonical spelling. */
static void test_every_spelling_finds_its_unit(void **state)
{
    (void)state;
    for (size_t i = 0; i < fr_unit_count(); i++) {
        const fr_unit *u = fr_unit_at(i);
        char spellings[512];
        snprintf(spellings, sizeof spellings, "%s%s%s", u->name, u->aliases ? "|" : "",
                 u->aliases ? u->aliases : "");
        for (char *save = NULL, *w = strtok_r(spellings, "|", &save); w;
             w = strtok_r(NULL, "|", &save)) {
            char upper[64];
            size_t n = 0;
            for (; w[n] && n + 1 < sizeof upper; n++)
                upper[n] = (char)toupper((unsigned char)w[n]);
            upper[n] = '\0';
            if (fr_unit_find(w) != u || fr_unit_find(upper) != u)
                fail_msg("'%s' (or '%s') does not find unit '%s'", w, upper, u->name);
        }
    }
}

static void test_parse_errors(void **state)
{
    (void)state;
    parse_fails("12 kg", FR_KIND_STIFFNESS, "needs a stiffness (e.g. lb/in, N/m), got kg (mass)");
    parse_fails("12", FR_KIND_STIFFNESS, "has no unit (needs a stiffness, e.g. lb/in, N/m)");
    parse_fails("", FR_KIND_LENGTH, "has no value");
    parse_fails("abc", FR_KIND_LENGTH, "is not a number: 'abc'");
    parse_fails("nan lb", FR_KIND_MASS, "is not finite");
    parse_fails("inf", FR_KIND_RATIO, "is not finite");
    parse_fails("1e400 lb", FR_KIND_MASS, "out of range");
    parse_fails("1e308 lb*s^2/in", FR_KIND_MASS, "out of range");
    parse_fails("12 furlongs", FR_KIND_LENGTH, "unknown unit 'furlongs'");
    parse_fails("1 2 in", FR_KIND_LENGTH, "is not one number");
    parse_fails("0x10 in", FR_KIND_LENGTH, "unknown unit");
    parse_fails("1,5 mm", FR_KIND_LENGTH, "the decimal separator is '.'");
    parse_fails("30 percent", FR_KIND_SPEED, "needs a speed (e.g. mph, km/h, m/s), got percent (ratio)");
    parse_fails("3 Hz", FR_KIND_RATIO, "needs a ratio");
}

static void test_display_units(void **state)
{
    (void)state;
    for (int k = 0; k < FR_KIND_COUNT_; k++) {
        const fr_unit *si = fr_unit_display((fr_unit_kind)k, FR_UNITS_SI);
        const fr_unit *imp = fr_unit_display((fr_unit_kind)k, FR_UNITS_IMPERIAL);
        assert_non_null(si);
        assert_non_null(imp);
        assert_int_equal(si->kind, k);
        assert_int_equal(imp->kind, k);
        assert_true(strlen(fr_unit_kind_name((fr_unit_kind)k)) > 0);
        /* one choice: the presentation table's, and the same conversion as its display unit
         * wherever the spelling is the same unit (lengths, masses, forces differ by design) */
        for (int sys = 0; sys < 2; sys++) {
            fr_unit_system us = sys ? FR_UNITS_IMPERIAL : FR_UNITS_SI;
            const fr_unit *u = sys ? imp : si;
            assert_string_equal(u->name, fr_display_value_unit(us, (fr_unit_kind)k));
            const fr_display_unit *d = fr_display_unit_of(us, k, FR_SCALE_PART);
            if (k != FR_KIND_LENGTH && k != FR_KIND_MASS && k != FR_KIND_FORCE) {
                double x = NAN;
                assert_true(fr_unit_from_si_as(u, (fr_unit_kind)k, 7.0, &x));
                if (!(fabs(x - fr_display_from_si(d, 7.0)) <= 1e-12 * fabs(x)))
                    fail_msg("kind %d system %d: %s gives %g, display %s gives %g", k, sys,
                             u->name, x, d->ascii, fr_display_from_si(d, 7.0));
            }
        }
    }
    assert_string_equal(fr_unit_display(FR_KIND_STIFFNESS, FR_UNITS_SI)->name, "N/mm");
    assert_string_equal(fr_unit_display(FR_KIND_FORCE, FR_UNITS_IMPERIAL)->name, "lbf");
    assert_string_equal(fr_unit_display(FR_KIND_STIFFNESS, FR_UNITS_IMPERIAL)->name, "lb/in");
    assert_string_equal(fr_unit_display(FR_KIND_MASS, FR_UNITS_SI)->name, "kg");
    fr_unit_system s;
    assert_true(fr_unit_system_parse("Imperial", &s) && s == FR_UNITS_IMPERIAL);
    assert_true(fr_unit_system_parse("si", &s) && s == FR_UNITS_SI);
    assert_false(fr_unit_system_parse("cgs", &s));
}

/* A weight shows as the mass it weighs: 2986 N of sprung weight reads 304.5 kg in SI and
 * 671.3 lb in imperial; a force that is not a weight (a tire load) stays N / lb. What a
 * quantity is, its descriptor says, whatever its name or unit text. */
static void test_weight_is_one_kind(void **state)
{
    (void)state;
    const fr_quantity *weights[] = {&FR_Q_sprung_weight_n, &FR_Q_unsprung_weight_n,
                                    &FR_Q_design_weight_for_freq_n};
    for (size_t i = 0; i < sizeof weights / sizeof weights[0]; i++)
        assert_int_equal(fr_display_kind_of(weights[i]), FR_DISPLAY_WEIGHT);
    const fr_quantity *forces[] = {&FR_Q_step_tire_load_max_n, &FR_Q_half_front_tire_load_max_n,
                                   &FR_Q_force_n};
    for (size_t i = 0; i < sizeof forces / sizeof forces[0]; i++)
        assert_int_equal(fr_display_kind_of(forces[i]), FR_KIND_FORCE);
    /* a weighted acceleration keeps its kind; a share in per cent is shown as exported */
    assert_int_equal(fr_display_kind_of(&FR_Q_weighted_rms_accel_m_per_s2), FR_KIND_ACCEL);
    assert_int_equal(fr_display_kind_of(&FR_Q_unsprung_change_pct), -1);
    assert_int_equal(fr_display_kind_of(NULL), -1);
    /* written in vehicle-file units (a sweep's metric): a weight as a force, a number as a ratio,
     * an area or a share in per cent as exported */
    fr_unit_kind k = FR_KIND_TIME;
    assert_true(fr_display_unit_kind_of(&FR_Q_sprung_weight_n, &k) && k == FR_KIND_FORCE);
    assert_true(fr_display_unit_kind_of(&FR_Q_damping_ratio, &k) && k == FR_KIND_RATIO);
    assert_true(fr_display_unit_kind_of(&FR_Q_critical_damping_n_s_per_m, &k) &&
                k == FR_KIND_DAMPING);
    assert_false(fr_display_unit_kind_of(&FR_Q_radius_gyration_sq_m2, &k));
    assert_false(fr_display_unit_kind_of(&FR_Q_unsprung_change_pct, &k));
    assert_false(fr_display_unit_kind_of(NULL, &k));
    const fr_display_unit *si = fr_display_unit_of(FR_UNITS_SI, FR_DISPLAY_WEIGHT, FR_SCALE_PART);
    const fr_display_unit *imp =
        fr_display_unit_of(FR_UNITS_IMPERIAL, FR_DISPLAY_WEIGHT, FR_SCALE_PART);
    assert_string_equal(si->text, "kg");
    assert_string_equal(imp->text, "lb");
    assert_true(rel(fr_display_from_si(si, 2986.0), 2986.0 / 9.80665) < 1e-12);
    assert_true(rel(fr_display_from_si(imp, 2986.0), 2986.0 / (0.45359237 * 9.80665)) < 1e-12);
}

/* A system's summary and the matrix-entry units come from the display-units layer: the
 * kind's own unit where one coordinate pair is two displacements, and per radian otherwise;
 * every one converts as its text says. */
static void test_system_summary_and_matrix_units(void **state)
{
    (void)state;
    char buf[96];
    fr_display_system_summary(FR_UNITS_IMPERIAL, buf, sizeof buf);
    assert_string_equal(buf, "imperial (in, ft, lb, mph)");
    fr_display_system_summary(FR_UNITS_SI, buf, sizeof buf);
    assert_string_equal(buf, "SI (mm, m, kg, km/h)");
    const fr_unit_system sys[2] = {FR_UNITS_SI, FR_UNITS_IMPERIAL};
    for (int s = 0; s < 2; s++) {
        assert_ptr_equal(fr_display_matrix_unit(sys[s], FR_MATRIX_STIFFNESS, 0),
                         fr_display_unit_of(sys[s], FR_KIND_STIFFNESS, FR_SCALE_PART));
        assert_ptr_equal(fr_display_matrix_unit(sys[s], FR_MATRIX_MASS, 2),
                         fr_display_unit_of(sys[s], FR_KIND_INERTIA, FR_SCALE_PART));
        for (int m = FR_MATRIX_MASS; m <= FR_MATRIX_STIFFNESS; m++)
            for (int r = 1; r <= 2; r++) {
                const fr_display_unit *u = fr_display_matrix_unit(sys[s], (fr_display_matrix)m, r);
                assert_non_null(u);
                assert_true(u->si_per_unit > 0.0);
                if (!(m == FR_MATRIX_MASS && r == 2))
                    assert_non_null(strstr(u->text, m == FR_MATRIX_MASS ? "" : "/rad"));
            }
        assert_null(fr_display_matrix_unit(sys[s], FR_MATRIX_MASS, 3));
    }
    /* a mixed stiffness entry is the force unit per radian */
    assert_true(fr_display_matrix_unit(FR_UNITS_IMPERIAL, FR_MATRIX_STIFFNESS, 1)->si_per_unit ==
                fr_display_unit_of(FR_UNITS_IMPERIAL, FR_KIND_FORCE, FR_SCALE_PART)->si_per_unit);
    assert_true(fr_display_matrix_unit(FR_UNITS_IMPERIAL, FR_MATRIX_STIFFNESS, 2)->si_per_unit ==
                FR_LBF_N * FR_FT_M);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_every_unit),
        cmocka_unit_test(test_exact_conversions),
        cmocka_unit_test(test_spellings),
        cmocka_unit_test(test_every_spelling_finds_its_unit),
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_display_units),
        cmocka_unit_test(test_weight_is_one_kind),
        cmocka_unit_test(test_system_summary_and_matrix_units),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
