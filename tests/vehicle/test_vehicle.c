/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle files: every built-in loads with its documented SI values, model records, derived
 * values, the printed file loads back identically, --set overrides and their errors, the key
 * catalogue, formatting in the file's unit system. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/vehicle.h"

#define LBF_N (0.45359237 * 9.80665)
#define LB_IN_N_M (LBF_N / 0.0254)
#define LB_FT_N_M (LBF_N / 0.3048)

static void near_rel(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol * fabs(want)))
        fail_msg("%s: %.10g, expected %.10g (rel tol %g)", what, got, want, tol);
}

static fr_vehicle *load(const char *name)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_load_builtin(name, &err);
    if (!v)
        fail_msg("%s: %s", name, err.message);
    return v;
}

static fr_vehicle *parse(const char *text)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(text, strlen(text), "test.ini", &err);
    if (!v)
        fail_msg("%s", err.message);
    return v;
}

static double value(const fr_vehicle *v, const char *key)
{
    double x = NAN;
    if (!fr_vehicle_value(v, key, &x))
        fail_msg("%s has no %s", fr_vehicle_name(v), key);
    return x;
}

static void test_all_builtins_load(void **state)
{
    (void)state;
    assert_true(fr_builtin_count() >= 7);
    const char *required[] = {"course", "slide28", "jaguar", "mustang", "lightcar", "sedan", "clio"};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        assert_non_null(fr_builtin_find(required[i]));
    for (size_t i = 0; i < fr_builtin_count(); i++) {
        const fr_builtin *b = fr_builtin_at(i);
        fr_vehicle *v = load(b->name);
        assert_string_equal(fr_vehicle_name(v), b->name);
        assert_true(strlen(b->summary) > 0);
        assert_true(strlen(fr_vehicle_notes(v)) > 0);
        assert_true(strcmp(fr_vehicle_title(v), "") != 0);
        char src[64];
        snprintf(src, sizeof src, "builtin:%s", b->name);
        assert_string_equal(fr_vehicle_source(v), src);
        /* the text says where its numbers come from */
        assert_non_null(strstr(b->text, "Source"));
        fr_vehicle_destroy(v);
    }
    assert_null(fr_builtin_find("nope"));
    assert_null(fr_builtin_at(fr_builtin_count()));
}

static void test_course(void **state)
{
    (void)state;
    fr_vehicle *v = load("course");
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_IMPERIAL);
    fr_quarter_car q;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    /* slide 10: 1.907 lb-sec2/in = 333.95 kg (333.967 with standard g) */
    near_rel(q.sprung_mass_kg, 1.907 * LB_IN_N_M, 1e-12, "ms");
    near_rel(q.sprung_mass_kg, 333.967, 1e-5, "ms kg");
    near_rel(q.unsprung_mass_kg, 0.336 * LB_IN_N_M, 1e-12, "mus");
    near_rel(q.unsprung_mass_kg, 58.84, 1e-3, "mus kg");
    near_rel(q.spring_rate_n_per_m, 117.6 * LB_IN_N_M, 1e-12, "ks");
    near_rel(q.spring_rate_n_per_m, 21.00 * 980.665, 1e-3, "ks as 21.00 kgf/cm (slide 10)");
    near_rel(q.tire_rate_n_per_m, 2266.5 * LB_IN_N_M, 1e-12, "kt");
    /* slide 10 prints 404.68 kgf/cm; exactly it is 404.75 (the slide rounds its factors) */
    near_rel(q.tire_rate_n_per_m, 404.68 * 980.665, 3e-4, "kt as 404.68 kgf/cm (slide 10)");
    /* zeta 0.3 -> cs = 2 zeta sqrt(ks ms) */
    near_rel(q.damping_n_s_per_m, 0.6 * sqrt(q.spring_rate_n_per_m * q.sprung_mass_kg), 1e-12, "cs");
    assert_true(q.tire_damping_n_s_per_m == 0.0);
    fr_study s;
    fr_vehicle_study(v, &s);
    near_rel(s.imbalance_mass_kg, 0.45359237, 1e-15, "imbalance mass");
    near_rel(s.imbalance_radius_m, 12 * 0.0254, 1e-15, "imbalance radius");
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    near_rel(g.rolling_radius_m, 14.09 * 0.0254, 1e-15, "rolling radius");
    near_rel(g.rolling_radius_m, 0.3579, 1e-4, "rolling radius (slide 67: 0.3579 m)");
    /* no body: the pitch plane is absent, with a reason */
    fr_pitch_plane p;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "body.sprung_mass"));
    assert_false(fr_vehicle_has(v, "body.sprung_mass"));
    fr_vehicle_destroy(v);
}

static void test_slide28(void **state)
{
    (void)state;
    fr_vehicle *v = load("slide28");
    near_rel(value(v, "quarter.sprung_mass"), 920 * 0.45359237, 1e-12, "Ws");
    near_rel(value(v, "quarter.unsprung_weight"), 145 * 0.45359237, 1e-12, "Wus");
    near_rel(value(v, "quarter.spring_rate"), 193.3 * LB_IN_N_M, 1e-12, "k");
    near_rel(value(v, "speed"), 30 * 0.44704, 1e-12, "V");
    const double *chg = NULL;
    size_t n = fr_vehicle_list(v, "study.unsprung_changes", &chg);
    assert_int_equal(n, 11);
    near_rel(chg[0], -0.5, 1e-15, "first change");
    near_rel(chg[10], 1.0, 1e-15, "last change");
    /* no tire rate on the slide: the quarter car record is not available */
    fr_quarter_car q;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "quarter.tire_rate"));
    fr_vehicle_destroy(v);
}

static void test_jaguar(void **state)
{
    (void)state;
    fr_vehicle *v = load("jaguar");
    fr_pitch_plane p;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_OK);
    near_rel(p.sprung_mass_kg, 96.91 * LBF_N / 0.3048, 1e-12, "Ms");
    near_rel(p.sprung_mass_kg, 3118 * 0.45359237, 1e-4, "Ms = 3118 lb");
    near_rel(p.pitch_inertia_kg_m2, 1130.5 * LBF_N * 0.3048, 1e-12, "J");
    near_rel(p.cg_to_front_m, 4.32 * 0.3048, 1e-12, "lf");
    near_rel(p.cg_to_rear_m, 4.18 * 0.3048, 1e-12, "lr");
    near_rel(p.front_rate_n_per_m, 2364.0 * LB_FT_N_M, 1e-12, "kf");
    near_rel(p.rear_rate_n_per_m, 2841.6 * LB_FT_N_M, 1e-12, "kr");
    near_rel(p.front_damping_ratio, 0.3, 1e-15, "zeta f");
    near_rel(p.rear_damping_ratio, 0.3, 1e-15, "zeta r");
    /* K^2 = J/Ms = 11.6654 ft^2 (slide 97) */
    near_rel(p.pitch_inertia_kg_m2 / p.sprung_mass_kg / (0.3048 * 0.3048), 11.6654, 1e-5, "K^2");
    near_rel(value(v, "wheelbase"), 8.5 * 0.3048, 1e-12, "l");
    fr_study s;
    fr_vehicle_study(v, &s);
    near_rel(s.speed_m_per_s, 66.5 * 0.44704, 1e-12, "V");
    near_rel(s.bump_height_m, 2 * 0.0254, 1e-12, "h");
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    assert_string_equal(g.style, "sports");
    double length = g.front_overhang_m + g.wheelbase_m + g.rear_overhang_m;
    assert_true(length > 4.3 && length < 4.7);
    assert_true(g.body_height_m > 1.25 && g.body_height_m < 1.45);
    assert_true(g.seat_front_m > 0 && g.seat_front_m < g.wheelbase_m);
    assert_true(!isnan(g.seat_rear_m));
    /* formatting: as written, and in the imperial system */
    char buf[64];
    fr_vehicle_format_key(v, "body.sprung_mass", buf, sizeof buf);
    assert_string_equal(buf, "96.91 lb-s^2/ft");
    fr_vehicle_format_si(v, FR_KIND_MASS, p.sprung_mass_kg, 4, buf, sizeof buf);
    assert_string_equal(buf, "3118 lb");
    fr_vehicle_format_si(v, FR_KIND_STIFFNESS, p.front_rate_n_per_m, 4, buf, sizeof buf);
    assert_string_equal(buf, "197 lb/in");
    fr_vehicle_format_as_key(v, "front.ride_rate", 2000 * LB_FT_N_M, 4, buf, sizeof buf);
    assert_string_equal(buf, "2000 lb/ft");
    fr_vehicle_format_as_key(v, "body.cg_height", 0.5, 3, buf, sizeof buf);
    assert_string_equal(buf, "19.7 in"); /* the file wrote cg_height in inches */
    fr_vehicle_format_key(v, "study.speeds", buf, sizeof buf);
    assert_string_equal(buf, "20, 40, 60, 80 mph");
    /* The quarter car comes from the front corner with the estimated wheel and tire: the
     * per-wheel ride rate is half the axle's 2364 lb/ft, so ks = RR kt/(kt - RR). */
    fr_quarter_car q;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    const double lb_in = 4.4482216152605 / 0.0254, rr = 2364.0 / 12.0 / 2.0;
    assert_true(fabs(q.spring_rate_n_per_m / lb_in - rr * 1000.0 / (1000.0 - rr)) < 1e-6);
    assert_true(fabs(q.tire_rate_n_per_m / lb_in - 1000.0) < 1e-9);
    assert_true(fabs(q.unsprung_mass_kg - 95.0 * 0.45359237) < 1e-9);
    assert_true(fabs(q.sprung_mass_kg - 3118.0 * 0.45359237 * 4.18 / 8.5 / 2.0) < 0.5);
    /* no roll data: no full car */
    fr_full_car f;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_full_car(v, &f, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "roll_inertia"));
    fr_vehicle_destroy(v);
}

static void test_mustang(void **state)
{
    (void)state;
    fr_vehicle *v = load("mustang");
    /* ride rate RR = ks kt/(ks+kt): 127 lb/in front, 92.3 rear per wheel (problems 1-2) */
    double kf = value(v, "front.ride_rate"), kr = value(v, "rear.ride_rate");
    near_rel(kf, 2 * 143.0 * 1198.0 / (143.0 + 1198.0) * LB_IN_N_M, 1e-12, "kf");
    near_rel(kf / 2 / LB_IN_N_M, 127.0, 0.01, "front ride rate 127 lb/in");
    near_rel(kr / 2 / LB_IN_N_M, 92.3, 0.001, "rear ride rate 92.3 lb/in");
    /* derived body: Ms from the tire loads, c.g. from their split, J from the dynamic index */
    double ms = value(v, "body.sprung_mass");
    near_rel(ms, 2 * (957.0 + 730.0) * 0.45359237, 1e-12, "Ms");
    double lf = value(v, "cg_to_front"), lr = value(v, "cg_to_rear");
    near_rel(lf, 100.6 * 0.0254 * 730.0 / (957.0 + 730.0), 1e-12, "lf");
    near_rel(lf + lr, 100.6 * 0.0254, 1e-12, "l");
    near_rel(value(v, "pitch_inertia"), 1.1 * ms * lf * lr, 1e-12, "J");
    /* frequency check against the source: f = sqrt(RR g / W)/2pi = 1.14 Hz front */
    double wf = value(v, "front.corner_weight");
    double ff = sqrt(kf / 2 / wf) / (2 * M_PI);
    near_rel(ff, sqrt(127.75 * 386.0886 / 957.0) / (2 * M_PI), 1e-3, "front frequency");
    fr_pitch_plane p;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_OK);
    fr_vehicle_destroy(v);
}

static void test_lightcar_full_car(void **state)
{
    (void)state;
    fr_vehicle *v = load("lightcar");
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);
    fr_full_car f;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_full_car(v, &f, &err), FR_OK);
    near_rel(f.sprung_mass_kg, 656, 1e-15, "M");
    near_rel(f.pitch_inertia_kg_m2, 1000, 1e-15, "Iy");
    near_rel(f.roll_inertia_kg_m2, 500, 1e-15, "Ix");
    near_rel(f.cg_to_front_m, 0.8, 1e-15, "lf");
    near_rel(f.cg_to_rear_m, 1.29, 1e-15, "lr");
    near_rel(f.half_track_front_m, 0.87, 1e-15, "half track f");
    near_rel(f.half_track_rear_m, 0.87, 1e-15, "half track r");
    near_rel(f.spring_front_n_per_m, 15000, 1e-15, "ks f");
    near_rel(f.spring_rear_n_per_m, 8650, 1e-15, "ks r");
    near_rel(f.damper_front_n_s_per_m, 1189, 1e-15, "cs f");
    near_rel(f.damper_rear_n_s_per_m, 802, 1e-15, "cs r");
    near_rel(f.tire_rate_front_n_per_m, 150000, 1e-15, "kt f");
    near_rel(f.tire_rate_rear_n_per_m, 150000, 1e-15, "kt r");
    near_rel(f.tire_damping_front_n_s_per_m, 1500, 1e-15, "ct f");
    near_rel(f.tire_damping_rear_n_s_per_m, 1500, 1e-15, "ct r");
    near_rel(f.unsprung_front_kg, 41, 1e-15, "mu f");
    near_rel(f.unsprung_rear_kg, 46, 1e-15, "mu r");
    /* the pitch plane of the same car: axle rates 2 ks kt/(ks+kt) */
    fr_pitch_plane p;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_OK);
    near_rel(p.front_rate_n_per_m, 2 * 15000.0 * 150000 / 165000, 1e-12, "kf");
    /* damping ratio of the front end from its dampers: 2 c / (2 sqrt(kf m_end)) */
    double m_end = 656 * 1.29 / 2.09;
    near_rel(p.front_damping_ratio, 2 * 1189 / (2 * sqrt(p.front_rate_n_per_m * m_end)), 1e-12,
             "zeta f");
    /* quarter car from the front corner */
    fr_quarter_car q;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    near_rel(q.sprung_mass_kg, m_end / 2, 1e-12, "corner ms");
    near_rel(q.unsprung_mass_kg, 41, 1e-15, "corner mus");
    near_rel(q.damping_n_s_per_m, 1189, 1e-15, "corner cs");
    near_rel(q.tire_damping_n_s_per_m, 1500, 1e-15, "corner ct");
    fr_vehicle_destroy(v);
}

static void test_sedan_clio_lmv(void **state)
{
    (void)state;
    fr_vehicle *v = load("sedan");
    fr_quarter_car q;
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    near_rel(q.sprung_mass_kg, 400, 1e-15, "Ms");
    near_rel(q.unsprung_mass_kg, 40, 1e-15, "Mu");
    near_rel(q.spring_rate_n_per_m, 21000, 1e-15, "Ks");
    near_rel(q.damping_n_s_per_m, 1500, 1e-15, "Cs");
    near_rel(q.tire_rate_n_per_m, 150000, 1e-15, "Kt");
    near_rel(value(v, "bump_height"), 0.1, 1e-15, "step");
    fr_pitch_plane p;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, &err), FR_OK);
    /* one side of the car is the paper's half car: 400 kg, 1100 kg m^2 */
    near_rel(p.sprung_mass_kg / 2, 400, 1e-15, "half-car Ms");
    near_rel(p.pitch_inertia_kg_m2 / 2, 1100, 1e-15, "half-car Iy");
    near_rel(p.cg_to_front_m, 1.4, 1e-15, "b");
    near_rel(p.cg_to_rear_m, 1.47, 1e-15, "c");
    fr_vehicle_destroy(v);

    v = load("clio");
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    near_rel(q.sprung_mass_kg, 168, 1e-15, "Ms");
    near_rel(q.unsprung_mass_kg, 38.42, 1e-15, "Mu");
    near_rel(q.spring_rate_n_per_m, 14900, 1e-15, "Ks");
    near_rel(q.damping_n_s_per_m, 475, 1e-15, "Cs");
    near_rel(q.tire_rate_n_per_m, 150000, 1e-15, "Kt");
    /* total sprung mass 672 kg = 8100 N / g - 4 x 38.42 kg (to the seed's rounding) */
    near_rel(value(v, "body.sprung_mass"), 8100 / 9.80665 - 4 * 38.42, 1e-3, "Ms total");
    /* wheelbase follows lf + lr = 2.472 m (the table's 1.650 m is wrong) */
    near_rel(value(v, "wheelbase"), 2.472, 1e-12, "l");
    near_rel(value(v, "laden_sprung_mass"), 168 + 63.5, 1e-15, "laden");
    fr_vehicle_destroy(v);

    v = load("lmv");
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, &err), FR_OK);
    near_rel(q.sprung_mass_kg, 60, 1e-15, "kerb");
    double laden = value(v, "quarter.laden_sprung_mass");
    near_rel(laden, 125, 1e-15, "laden");
    /* the errata's laden damping ratio 0.1375 */
    near_rel(q.damping_n_s_per_m / (2 * sqrt(q.spring_rate_n_per_m * laden)), 0.1375, 1e-12, "zeta");
    fr_vehicle_destroy(v);
}

/* The printed file loads again to the same values: `vehicle show` output is a usable file. */
static void test_write_ini_round_trip(void **state)
{
    (void)state;
    for (size_t i = 0; i < fr_builtin_count(); i++) {
        fr_vehicle *v = load(fr_builtin_at(i)->name);
        assert_int_equal(fr_vehicle_set(v, "speed = 50 mph", NULL), FR_OK);
        fr_strbuf sb = {0};
        assert_int_equal(fr_vehicle_write_ini(v, &sb, NULL), FR_OK);
        fr_vehicle *w = parse(fr_strbuf_cstr(&sb));
        for (size_t k = 0; k < fr_vehicle_key_count(); k++) {
            const fr_vehicle_key_info *info = fr_vehicle_key_at(k);
            char key[96];
            snprintf(key, sizeof key, "%s.%s", info->section, info->name);
            assert_int_equal(fr_vehicle_has(v, key), fr_vehicle_has(w, key));
            double a = NAN, b = NAN;
            fr_vehicle_value(v, key, &a);
            fr_vehicle_value(w, key, &b);
            if (!(a == b || (isnan(a) && isnan(b))))
                fail_msg("%s %s: %.17g vs %.17g", fr_vehicle_name(v), key, a, b);
            assert_string_equal(fr_vehicle_text(v, key), fr_vehicle_text(w, key));
        }
        near_rel(value(w, "speed"), 50 * 0.44704, 1e-12, "speed after --set");
        fr_strbuf_free(&sb);
        fr_vehicle_destroy(v);
        fr_vehicle_destroy(w);
    }
}

static void test_set_overrides(void **state)
{
    (void)state;
    fr_error err;
    fr_vehicle *v = load("course");
    /* a bare key that exists in several sections goes where the vehicle has it */
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_set(v, "damping_ratio=0.4", &err), FR_OK);
    fr_quarter_car q;
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    near_rel(q.damping_n_s_per_m, 0.8 * sqrt(q.spring_rate_n_per_m * q.sprung_mass_kg), 1e-12, "cs");
    assert_int_equal(fr_vehicle_set(v, "quarter.spring_rate = 100 lb/in", NULL), FR_OK);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    near_rel(q.spring_rate_n_per_m, 100 * LB_IN_N_M, 1e-12, "ks");
    assert_int_equal(fr_vehicle_set(v, "spring_rate=110 lb/in", NULL), FR_OK);
    near_rel(value(v, "quarter.spring_rate"), 110 * LB_IN_N_M, 1e-12, "bare ks");
    /* damping coefficient replaces the ratio */
    assert_int_equal(fr_vehicle_set(v, "quarter.damping=10 lb*s/in", NULL), FR_OK);
    assert_int_equal(fr_vehicle_quarter_car(v, &q, NULL), FR_OK);
    near_rel(q.damping_n_s_per_m, 10 * LB_IN_N_M, 1e-12, "cs given");
    assert_int_equal(fr_vehicle_set(v, "units=si", NULL), FR_OK);
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);

    struct {
        const char *set, *expect;
    } bad[] = {
        {"speed", "--set: expected key=value, got 'speed'"},
        {"sped=40 mph", "--set: unknown key 'sped' (did you mean 'study.speed'?)"},
        {"study.sped=40 mph", "--set: unknown key 'sped' in [study] (did you mean 'speed'?)"},
        {"stdy.speed=40 mph", "--set: unknown section [stdy] (did you mean [study]?)"},
        {"speed=40", "--set: study.speed has no unit (needs a speed, e.g. mph, km/h, m/s)"},
        {"speed=40 kg", "--set: study.speed needs a speed (e.g. mph, km/h, m/s), got kg (mass)"},
        {"quarter.spring_rate=12 kg", "needs a stiffness (e.g. lb/in, N/m), got kg (mass)"},
        {"spring_rate=-5 lb/in", "--set: quarter.spring_rate must be greater than zero, got -5 lb/in"},
        {"damping_ratio=2.5", "must be in [0, 2), got 2.5"},
        {"tire_rate=nan lb/in", "is not finite"},
        {"freq_max=0.01 Hz", "--set: [study] freq_max must be greater than freq_min"},
        {"road_class=Q", "--set: study.road_class must be one of A, B, C, D, E, F, G, H, got 'Q'"},
        {"ride_rate=100 lb/in", "--set: 'ride_rate' is ambiguous; write one of front.ride_rate, rear.ride_rate"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        fr_strbuf before = {0}, after = {0};
        fr_vehicle_write_ini(v, &before, NULL);
        fr_error_clear(&err);
        if (fr_vehicle_set(v, bad[i].set, &err) != FR_ERR_INPUT)
            fail_msg("--set %s should fail", bad[i].set);
        if (!strstr(err.message, bad[i].expect))
            fail_msg("--set %s: '%s' lacks '%s'", bad[i].set, err.message, bad[i].expect);
        assert_true(strncmp(err.message, "--set: ", 7) == 0);
        /* a failed override leaves the vehicle as it was */
        fr_vehicle_write_ini(v, &after, NULL);
        assert_string_equal(fr_strbuf_cstr(&before), fr_strbuf_cstr(&after));
        fr_strbuf_free(&before);
        fr_strbuf_free(&after);
    }
    fr_vehicle_destroy(v);

    /* geometry: the other distance follows the one set; wheelbase keeps lf */
    v = load("jaguar");
    assert_int_equal(fr_vehicle_set(v, "cg_to_front=4 ft", NULL), FR_OK);
    near_rel(value(v, "cg_to_rear"), 4.5 * 0.3048, 1e-12, "lr follows");
    assert_int_equal(fr_vehicle_set(v, "wheelbase=9 ft", NULL), FR_OK);
    near_rel(value(v, "cg_to_front"), 4 * 0.3048, 1e-12, "lf kept");
    near_rel(value(v, "cg_to_rear"), 5 * 0.3048, 1e-12, "lr follows wheelbase");
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_set(v, "cg_to_front=10 ft", &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "--set: impossible geometry"));
    /* both ends at once */
    assert_int_equal(fr_vehicle_set(v, "damping_ratio=0.25", NULL), FR_OK);
    fr_pitch_plane p;
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, NULL), FR_OK);
    near_rel(p.front_damping_ratio, 0.25, 1e-15, "zf");
    near_rel(p.rear_damping_ratio, 0.25, 1e-15, "zr");
    assert_int_equal(fr_vehicle_set(v, "front.ride_rate=2000 lb/ft", NULL), FR_OK);
    assert_int_equal(fr_vehicle_pitch_plane(v, &p, NULL), FR_OK);
    near_rel(p.front_rate_n_per_m, 2000 * LB_FT_N_M, 1e-12, "kf");
    fr_vehicle_destroy(v);

    /* ride rate set on a car that gives spring and tire rates: the spring rate follows */
    v = load("mustang");
    assert_int_equal(fr_vehicle_set(v, "front.ride_rate=200 lb/in", NULL), FR_OK);
    double kt = 1198 * LB_IN_N_M, rw = 100 * LB_IN_N_M;
    near_rel(value(v, "front.spring_rate"), rw * kt / (kt - rw), 1e-12, "ks from RR");
    fr_vehicle_destroy(v);
}

/* An imperial vehicle keeps the course's study defaults: 30 mph, 2 in, 1 lb at 12 in. */
static void test_imperial_study_defaults(void **state)
{
    (void)state;
    fr_vehicle *v = parse("[vehicle]\nname = imp\nunits = imperial\n[body]\n"
                          "cg_to_front = 50 in\ncg_to_rear = 55 in\nsprung_weight = 2000 lb\n");
    double x = 0;
    assert_false(fr_vehicle_value(v, "study.speed", &x));
    near_rel(x, 30 * 0.44704, 1e-12, "default speed (imperial)");
    assert_false(fr_vehicle_value(v, "study.bump_height", &x));
    near_rel(x, 2 * 0.0254, 1e-12, "default bump (imperial)");
    const double *sp = NULL;
    assert_int_equal(fr_vehicle_list(v, "speeds", &sp), 4);
    near_rel(sp[3], 80 * 0.44704, 1e-12, "default speeds (imperial)");
    fr_vehicle_destroy(v);
}

/* The key table is the one source of study defaults: its SI column for an SI car, and each
 * sweep's own list (the slide-28 contact table and the gain-unsprung family differ). */
static void test_study_defaults_from_the_key_table(void **state)
{
    (void)state;
    fr_vehicle *v = parse("[vehicle]\nname = si\nunits = si\n[body]\n"
                          "cg_to_front = 1.2 m\ncg_to_rear = 1.3 m\nsprung_mass = 1000 kg\n");
    const double *sp = NULL;
    assert_int_equal(fr_vehicle_list(v, "study.speeds", &sp), 4);
    for (int i = 0; i < 4; i++)
        near_rel(sp[i], 30.0 * (i + 1) / 3.6, 1e-12, "SI default speeds 30..120 km/h");
    double x = 0;
    assert_false(fr_vehicle_value(v, "study.speed", &x));
    near_rel(x, 50 / 3.6, 1e-12, "SI default speed");
    assert_int_equal(fr_vehicle_list(v, "study.unsprung_changes", &sp), 11);
    near_rel(sp[4], -0.19, 1e-12, "slide 28's fifth change");
    assert_int_equal(fr_vehicle_list(v, "study.unsprung_gain_changes", &sp), 5);
    near_rel(sp[1], -0.25, 1e-12, "gain-unsprung's second change");
    assert_int_equal(fr_vehicle_list(v, "study.frequency_ratios", &sp), 6);
    near_rel(sp[0], 0.7, 1e-12, "flat-ride family's first ratio");
    fr_vehicle_destroy(v);
}

static void test_presence_defaults_and_derivations(void **state)
{
    (void)state;
    fr_vehicle *v = parse("[vehicle]\nname = tiny\n[body]\ncg_to_front = 1.2 m\n"
                          "cg_to_rear = 1.3 m\n  ; indented comment\n  sprung_weight = 2000 lb\n"
                          "[study]\nspeeds = 10 20 30 km/h # three speeds\n");
    assert_string_equal(fr_vehicle_title(v), "tiny");
    assert_string_equal(fr_vehicle_notes(v), "");
    assert_true(fr_vehicle_has(v, "body.wheelbase")); /* derived */
    near_rel(value(v, "wheelbase"), 2.5, 1e-15, "l = lf + lr");
    near_rel(value(v, "front.corner_weight"), 2000 * 0.45359237 * 1.3 / 2.5 / 2, 1e-12, "cw f");
    assert_false(fr_vehicle_has(v, "body.pitch_inertia"));
    double x = 0;
    assert_false(fr_vehicle_value(v, "body.pitch_inertia", &x));
    assert_true(isnan(x));
    /* absent study keys give their documented defaults, in the vehicle's unit system: this
     * file is mostly SI, so 50 km/h and 50 mm rather than 30 mph and 2 in converted */
    assert_false(fr_vehicle_value(v, "study.speed", &x));
    near_rel(x, 50 / 3.6, 1e-12, "default speed (si)");
    assert_false(fr_vehicle_value(v, "study.bump_height", &x));
    near_rel(x, 0.050, 1e-12, "default bump (si)");
    assert_false(fr_vehicle_value(v, "study.imbalance_radius", &x));
    near_rel(x, 0.300, 1e-12, "default imbalance radius (si)");
    assert_false(fr_vehicle_value(v, "front.damping_ratio", &x));
    near_rel(x, 0.3, 1e-15, "default zeta");
    /* ambiguous bare key */
    assert_false(fr_vehicle_value(v, "damping_ratio", &x));
    const double *sp = NULL;
    assert_int_equal(fr_vehicle_list(v, "speeds", &sp), 3);
    near_rel(sp[2], 30 / 3.6, 1e-12, "speed list");
    fr_study s;
    fr_vehicle_study(v, &s);
    assert_int_equal(s.road_class, 'C');
    assert_false(s.road_smooth);
    assert_int_equal(s.seed, 1);
    assert_false(s.model_coupled);
    fr_geometry g;
    fr_vehicle_geometry(v, &g);
    near_rel(g.front_overhang_m, 0.75, 1e-12, "default overhang 0.3 l");
    assert_true(isnan(g.seat_front_m));
    /* the file's units decide the display system when `units` is absent */
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_SI);
    fr_error err;
    fr_error_clear(&err);
    assert_int_equal(fr_vehicle_require(v, "body.roll_inertia", "the full car", &x, &err),
                     FR_ERR_INPUT);
    assert_string_equal(err.message, "vehicle 'tiny' has no body.roll_inertia (needed for the full car)");
    fr_vehicle_destroy(v);

    v = parse("[vehicle]\nname = imp\n[quarter]\nsprung_weight = 736 lb\nspring_rate = 117.6 lb/in\n"
              "unsprung_weight = 130 lb\ntire_rate = 2266.5 lb/in\n");
    assert_int_equal(fr_vehicle_unit_system(v), FR_UNITS_IMPERIAL);
    fr_vehicle *c = fr_vehicle_clone(v);
    assert_non_null(c);
    fr_vehicle_destroy(v);
    assert_string_equal(fr_vehicle_name(c), "imp");
    fr_vehicle_destroy(c);
    fr_vehicle_destroy(NULL);
}

static void test_key_catalogue(void **state)
{
    (void)state;
    size_t n = fr_vehicle_key_count();
    assert_true(n > 60);
    for (size_t i = 0; i < n; i++) {
        const fr_vehicle_key_info *a = fr_vehicle_key_at(i);
        assert_true(strlen(a->meaning) > 0);
        assert_non_null(a->default_text);
        if (a->type == FR_KEY_CHOICE)
            assert_non_null(a->choices);
        for (size_t j = i + 1; j < n; j++) {
            const fr_vehicle_key_info *b = fr_vehicle_key_at(j);
            if (strcmp(a->section, b->section) == 0)
                assert_string_not_equal(a->name, b->name);
        }
    }
    assert_null(fr_vehicle_key_at(n));
}

/* Every physical key has a plausible (soft) range inside its resolvable (hard) one, the
 * built-in vehicles lie inside the soft ranges, and a value outside gives one warning with its
 * file:line and key (it still loads). */
static void test_key_ranges(void **state)
{
    (void)state;
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        if (k->type != FR_KEY_NUMBER && k->type != FR_KEY_LIST)
            continue;
        if (!(k->range.hard_min <= k->range.soft_min && k->range.soft_min <= k->range.soft_max &&
              k->range.soft_max <= k->range.hard_max))
            fail_msg("%s.%s: ranges not nested", k->section, k->name);
    }
    for (size_t b = 0; b < fr_builtin_count(); b++) {
        fr_error err = { 0 };
        fr_vehicle *v = fr_vehicle_load_builtin(fr_builtin_at(b)->name, &err);
        assert_non_null(v);
        fr_strbuf w = { 0 };
        size_t n = fr_vehicle_warnings(v, &w);
        if (n)
            fail_msg("%s: %s", fr_builtin_at(b)->name, fr_strbuf_cstr(&w));
        fr_strbuf_free(&w);
        fr_vehicle_destroy(v);
    }
    const char *text = "[vehicle]\nname = light\n[quarter]\nsprung_mass = 300 kg\n"
                       "unsprung_mass = 1 kg\nspring_rate = 20000 N/m\ntire_rate = 200000 N/m\n";
    fr_error err = { 0 };
    fr_vehicle *v = fr_vehicle_parse(text, strlen(text), "light.ini", &err);
    assert_non_null(v);
    fr_strbuf w = { 0 };
    assert_int_equal(fr_vehicle_warnings(v, &w), 1);
    assert_non_null(strstr(fr_strbuf_cstr(&w), "light.ini:5: warning: quarter.unsprung_mass = 1 kg"));
    assert_non_null(strstr(fr_strbuf_cstr(&w), "plausible range 5 to 500 kg"));
    fr_strbuf_reset(&w);
    assert_int_equal(fr_vehicle_set(v, "quarter.unsprung_mass=40 kg", &err), FR_OK);
    assert_int_equal(fr_vehicle_warnings(v, &w), 0);
    assert_int_equal(fr_vehicle_set(v, "quarter.spring_rate=1 N/m", &err), FR_OK);
    assert_int_equal(fr_vehicle_warnings(v, &w), 1);
    assert_non_null(strstr(fr_strbuf_cstr(&w), "--set: warning: quarter.spring_rate"));
    /* and beyond the hard range an error naming the key */
    assert_int_equal(fr_vehicle_set(v, "quarter.spring_rate=0.5 N/m", &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "quarter.spring_rate is outside the range"));
    fr_strbuf_free(&w);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_all_builtins_load),
        cmocka_unit_test(test_course),
        cmocka_unit_test(test_slide28),
        cmocka_unit_test(test_jaguar),
        cmocka_unit_test(test_mustang),
        cmocka_unit_test(test_lightcar_full_car),
        cmocka_unit_test(test_sedan_clio_lmv),
        cmocka_unit_test(test_write_ini_round_trip),
        cmocka_unit_test(test_set_overrides),
        cmocka_unit_test(test_presence_defaults_and_derivations),
        cmocka_unit_test(test_imperial_study_defaults),
        cmocka_unit_test(test_study_defaults_from_the_key_table),
        cmocka_unit_test(test_key_catalogue),
        cmocka_unit_test(test_key_ranges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
