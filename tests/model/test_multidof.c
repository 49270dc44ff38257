/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Half car and full car: matrices, undamped and damped modes, classification, seed 002. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "flatride/multidof.h"
#include "flatride/pitch.h"
#include "flatride/response.h"

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.8g, want %.8g +- %.3g\n", what, got, want, tol);
        fail();
    }
}

/* Seed 002, Table 1 (errata: the results use the rear spring 8650; Iy 1000). */
static fr_full_car seed002(void)
{
    fr_full_car c = { 0 };
    c.sprung_mass_kg = 656;
    c.pitch_inertia_kg_m2 = 1000;
    c.roll_inertia_kg_m2 = 500;
    c.cg_to_front_m = 0.8;
    c.cg_to_rear_m = 1.29;
    c.half_track_front_m = c.half_track_rear_m = 0.87;
    c.spring_front_n_per_m = 15000;
    c.spring_rear_n_per_m = 8650;
    c.damper_front_n_s_per_m = 1189;
    c.damper_rear_n_s_per_m = 802;
    c.tire_rate_front_n_per_m = c.tire_rate_rear_n_per_m = 150000;
    c.tire_damping_front_n_s_per_m = c.tire_damping_rear_n_s_per_m = 1500;
    c.unsprung_front_kg = 41;
    c.unsprung_rear_kg = 46;
    return c;
}

static const fr_mode *find(const fr_mode *m, int n, const char *label)
{
    for (int i = 0; i < n; i++)
        if (strcmp(m[i].label, label) == 0)
            return &m[i];
    return NULL;
}

static void quarter_eigen(double ms, double mu, double ks, double kt, double *lo, double *hi)
{
    double a = ms * mu, b = -(ms * (ks + kt) + mu * ks), c = ks * kt;
    double d = sqrt(b * b - 4 * a * c);
    *hi = sqrt((-b + d) / (2 * a)) / (2 * M_PI);
    *lo = sqrt((2 * c) / (-b + d)) / (2 * M_PI);
}

static void matrices_are_symmetric(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system s;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    assert_int_equal(s.n, 7);
    assert_int_equal(s.m, 4);
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++) {
            near(s.K[i][j], s.K[j][i], 1e-9, "K symmetric");
            near(s.C[i][j], s.C[j][i], 1e-9, "C symmetric");
        }
    near(s.K[0][0], 2 * 15000 + 2 * 8650, 1e-9, "K bounce");
    near(s.K[0][1], 2 * 15000 * 0.8 - 2 * 8650 * 1.29, 1e-9, "K bounce-pitch");
    near(s.K[1][1], 2 * 15000 * 0.64 + 2 * 8650 * 1.29 * 1.29, 1e-9, "K pitch");
    near(s.K[2][2], 2 * (15000 + 8650) * 0.87 * 0.87, 1e-9, "K roll");
    near(s.K[3][3], 15000 + 150000, 1e-9, "K wheel FL");
    near(s.Kr[3][0], 150000, 0, "tire onto FL");
    near(s.Cr[6][3], 1500, 0, "tire damping onto RR");
    near(s.input_behind_front_m[2], 2.09, 1e-12, "rear input delay distance");
}

/* Every system says what each coordinate is by its kind: exactly pitch and roll turn, and a
 * wheel (and only a wheel) names the quantity of its own hop mode's frequency. */
static void dofs_have_their_kinds(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_quarter_car q = {.sprung_mass_kg = 300, .unsprung_mass_kg = 40,
                        .spring_rate_n_per_m = 20000, .tire_rate_n_per_m = 200000,
                        .damping_n_s_per_m = 1500};
    fr_pitch_plane p = {.sprung_mass_kg = 1200, .pitch_inertia_kg_m2 = 1800,
                        .cg_to_front_m = 1.2, .cg_to_rear_m = 1.4, .front_rate_n_per_m = 40000,
                        .rear_rate_n_per_m = 45000, .front_damping_ratio = 0.3,
                        .rear_damping_ratio = 0.3};
    fr_mdof_system s[4];
    assert_int_equal(fr_quarter_car_system(&q, &s[0], NULL), FR_OK);
    assert_int_equal(fr_half_car_system(&c, &s[1], NULL), FR_OK);
    assert_int_equal(fr_full_car_system(&c, &s[2], NULL), FR_OK);
    assert_int_equal(fr_pitch_plane_system(&p, &s[3], NULL), FR_OK);
    int rotations = 0;
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < s[k].n; i++) {
            const bool turns = s[k].kind[i] == FR_DOF_PITCH || s[k].kind[i] == FR_DOF_ROLL;
            assert_int_equal(fr_dof_is_rotation(s[k].kind[i]), turns);
            rotations += turns;
            if ((s[k].kind[i] == FR_DOF_WHEEL) != (s[k].hop_freq[i] != NULL))
                fail_msg("system %d: coordinate '%s' and its hop quantity disagree", k,
                         s[k].dof_name[i]);
            if (s[k].hop_freq[i])
                assert_int_equal(s[k].hop_freq[i]->kind, FR_QK_FREQUENCY);
        }
    assert_int_equal(rotations, 4); /* half: pitch; full: pitch, roll; pitch plane: pitch */
    assert_ptr_equal(s[2].hop_freq[3], &FR_Q_wheel_hop_fl_hz);
    assert_ptr_equal(s[1].hop_freq[3], &FR_Q_wheel_hop_rear_hz);
}

/* Each mode names the quantity of its frequency whatever its label says: a full car whose
 * axles are alike has wheel modes that are neither one wheel nor one axle ("wheel hop
 * (mixed)"), and they still have a frequency quantity; the body modes are bounce, pitch, roll. */
static void modes_name_their_quantity(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    c.cg_to_rear_m = c.cg_to_front_m;
    c.unsprung_rear_kg = c.unsprung_front_kg;
    c.spring_rear_n_per_m = c.spring_front_n_per_m;
    c.damper_rear_n_s_per_m = c.damper_front_n_s_per_m;
    c.tire_rate_rear_n_per_m = c.tire_rate_front_n_per_m;
    c.tire_damping_rear_n_s_per_m = c.tire_damping_front_n_s_per_m;
    c.half_track_rear_m = c.half_track_front_m;
    fr_mdof_system s;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    fr_mode m[FR_MDOF_MAX_DOF];
    fr_damped_mode d[FR_MDOF_MAX_DOF];
    int nd = 0;
    assert_int_equal(fr_mdof_modes(&s, m, d, &nd, NULL), FR_OK);
    int body = 0;
    for (int k = 0; k < s.n; k++) {
        assert_non_null(m[k].freq);
        assert_int_equal(m[k].freq->kind, FR_QK_FREQUENCY);
        if (m[k].kind != FR_DOF_WHEEL) {
            const fr_quantity *want[3] = {&FR_Q_bounce_hz, &FR_Q_pitch_hz, &FR_Q_roll_hz};
            assert_ptr_equal(m[k].freq, want[m[k].kind]);
            body++;
        }
    }
    assert_int_equal(body, 3);
    for (int k = 0; k < nd; k++)
        assert_non_null(d[k].freq);
}

/* A mode says what it is as a kind, not only in its label: seed 002's full car has one roll
 * mode, and it turns; wheel modes are wheel modes. */
static void modes_have_kinds(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system s;
    fr_mode m[FR_MDOF_MAX_DOF];
    fr_damped_mode d[2 * FR_MDOF_MAX_DOF];
    int nd = 0;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s, m, d, &nd, NULL), FR_OK);
    int rolls = 0;
    for (int i = 0; i < s.n; i++) {
        static const char *const body[3] = {"bounce", "pitch", "roll"};
        if (m[i].kind == FR_DOF_WHEEL)
            assert_non_null(strstr(m[i].label, "wheel hop"));
        else
            assert_string_equal(m[i].label, body[m[i].kind]);
        rolls += m[i].kind == FR_DOF_ROLL;
    }
    assert_int_equal(rolls, 1);
    for (int i = 0; i < nd; i++)
        if (d[i].kind != FR_DOF_WHEEL)
            assert_true(strcmp(d[i].label, "bounce") == 0 || strcmp(d[i].label, "pitch") == 0 ||
                        strcmp(d[i].label, "roll") == 0);
}

static void seed002_modes(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system s;
    fr_mode m[FR_MDOF_MAX_DOF];
    fr_damped_mode d[2 * FR_MDOF_MAX_DOF];
    int nd = 0;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s, m, d, &nd, NULL), FR_OK);
    for (int i = 1; i < 7; i++)
        assert_true(m[i].freq_hz >= m[i - 1].freq_hz);
    const fr_mode *bounce = find(m, 7, "bounce");
    assert_non_null(bounce);
    /* errata: no reading of the tables reproduces the paper's 1.24 Hz; the model gives 1.30 */
    near(bounce->freq_hz, 1.297, 0.003, "bounce");
    assert_non_null(find(m, 7, "pitch"));
    assert_non_null(find(m, 7, "roll"));
    /* errata: the front wheels cannot be below sqrt((15000 + 150000)/41)/2pi = 10.097 Hz */
    const fr_mode *fi = find(m, 7, "front wheel hop (in phase)");
    const fr_mode *fa = find(m, 7, "front wheel hop (antiphase)");
    assert_non_null(fi);
    assert_non_null(fa);
    double bound = sqrt(165000.0 / 41.0) / (2 * M_PI);
    near(bound, 10.097, 0.001, "bound");
    assert_true(fi->freq_hz >= bound && fa->freq_hz >= bound);
    near(fi->freq_hz, 10.10, 0.01, "front wheels");
    assert_non_null(find(m, 7, "rear wheel hop (in phase)"));
    assert_non_null(find(m, 7, "rear wheel hop (antiphase)"));
    /* energies sum to one */
    for (int i = 0; i < 7; i++) {
        double t = 0;
        for (int j = 0; j < 7; j++)
            t += m[i].energy[j];
        near(t, 1.0, 1e-12, "energy fractions");
    }
    /* damped: 7 underdamped pairs; |lambda| and Im both reported, zeta in (0, 1) */
    assert_int_equal(nd, 7);
    for (int i = 0; i < nd; i++) {
        assert_true(d[i].damping_ratio > 0.0 && d[i].damping_ratio < 1.0);
        near(d[i].freq_im_hz, d[i].freq_abs_hz * sqrt(1 - d[i].damping_ratio * d[i].damping_ratio),
             1e-9, "Im = |lambda| sqrt(1 - zeta^2)");
    }
    /* the undamped limit: zero all dampers -> damped modes equal undamped ones */
    fr_full_car u = c;
    u.damper_front_n_s_per_m = u.damper_rear_n_s_per_m = 0;
    u.tire_damping_front_n_s_per_m = u.tire_damping_rear_n_s_per_m = 0;
    assert_int_equal(fr_full_car_system(&u, &s, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s, m, d, &nd, NULL), FR_OK);
    assert_int_equal(nd, 7);
    for (int i = 0; i < 7; i++) {
        near(d[i].freq_im_hz, m[i].freq_hz, 1e-7, "undamped state-space = K/M eigen");
        near(d[i].damping_ratio, 0.0, 1e-9, "zero damping");
    }
}

static void half_car_matches_full_car_in_phase_modes(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system s7, s4;
    fr_mode m7[FR_MDOF_MAX_DOF], m4[FR_MDOF_MAX_DOF];
    assert_int_equal(fr_full_car_system(&c, &s7, NULL), FR_OK);
    assert_int_equal(fr_half_car_system(&c, &s4, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s7, m7, NULL, NULL, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s4, m4, NULL, NULL, NULL), FR_OK);
    near(find(m4, 4, "bounce")->freq_hz, find(m7, 7, "bounce")->freq_hz, 1e-9, "bounce");
    near(find(m4, 4, "pitch")->freq_hz, find(m7, 7, "pitch")->freq_hz, 1e-9, "pitch");
    near(find(m4, 4, "wheel hop front")->freq_hz,
         find(m7, 7, "front wheel hop (in phase)")->freq_hz, 1e-9, "front hop");
    near(find(m4, 4, "wheel hop rear")->freq_hz,
         find(m7, 7, "rear wheel hop (in phase)")->freq_hz, 1e-9, "rear hop");
}

static void uncoupled_full_car_splits(void **state)
{
    (void)state;
    /* Symmetric car (lf = lr, equal corners): b = 0 and every mode is a quarter car with the
     * corner's share of mass, pitch or roll inertia. */
    fr_full_car c = seed002();
    c.cg_to_front_m = c.cg_to_rear_m = 1.2;
    c.spring_rear_n_per_m = c.spring_front_n_per_m;
    c.unsprung_rear_kg = c.unsprung_front_kg;
    c.half_track_rear_m = c.half_track_front_m;
    fr_mdof_system s;
    fr_mode m[FR_MDOF_MAX_DOF];
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s, m, NULL, NULL, NULL), FR_OK);
    double ks = c.spring_front_n_per_m, kt = c.tire_rate_front_n_per_m, mu = c.unsprung_front_kg;
    double lo, hi;
    quarter_eigen(c.sprung_mass_kg / 4, mu, ks, kt, &lo, &hi);
    near(find(m, 7, "bounce")->freq_hz, lo, 1e-9, "bounce = quarter car");
    /* the four wheel modes are nearly degenerate here and may mix front and rear; the one with
     * all four wheels in phase is the quarter car's wheel hop exactly */
    int hop = 0;
    for (int i = 0; i < 7; i++)
        hop += fabs(m[i].freq_hz - hi) < 1e-6;
    assert_int_equal(hop, 1);
    assert_non_null(find(m, 7, "bounce"));
    assert_non_null(find(m, 7, "pitch"));
    assert_non_null(find(m, 7, "roll"));
    quarter_eigen(c.pitch_inertia_kg_m2 / (4 * 1.2 * 1.2), mu, ks, kt, &lo, &hi);
    near(find(m, 7, "pitch")->freq_hz, lo, 1e-9, "pitch = quarter car on Iy/(4 l^2)");
    quarter_eigen(c.roll_inertia_kg_m2 / (4 * 0.87 * 0.87), mu, ks, kt, &lo, &hi);
    near(find(m, 7, "roll")->freq_hz, lo, 1e-9, "roll = quarter car on Ix/(4 t^2)");
    /* Zero coupling with lf != lr (kf lf = kr lr), stiff tires and light wheels: the 7-DOF
     * body modes are the uncoupled 2-DOF pitch-plane answers on the axle rates */
    fr_full_car u = seed002();
    u.cg_to_front_m = 1.0;
    u.cg_to_rear_m = 1.25;
    u.spring_front_n_per_m = 15000;
    u.spring_rear_n_per_m = 12000;
    u.tire_rate_front_n_per_m = u.tire_rate_rear_n_per_m = 1e9;
    u.unsprung_front_kg = u.unsprung_rear_kg = 0.01;
    assert_int_equal(fr_full_car_system(&u, &s, NULL), FR_OK);
    assert_int_equal(fr_mdof_modes(&s, m, NULL, NULL, NULL), FR_OK);
    fr_pitch_plane p = { u.sprung_mass_kg, u.pitch_inertia_kg_m2, 1.0, 1.25, 30000, 24000, 0, 0 };
    fr_pitch_result r;
    assert_int_equal(fr_pitch_analyse(&p, &r, NULL), FR_OK);
    near(r.coupling_b_m_per_s2, 0.0, 1e-12, "b = 0");
    near(r.bounce_freq_hz, r.bounce_uncoupled_hz, 1e-12, "2-DOF bounce uncoupled");
    near(find(m, 7, "bounce")->freq_hz, r.bounce_freq_hz, 1e-4 * r.bounce_freq_hz, "bounce vs 2-DOF");
    near(find(m, 7, "pitch")->freq_hz, r.pitch_freq_hz, 1e-4 * r.pitch_freq_hz, "pitch vs 2-DOF");
    /* no bounce in the pitch mode and no pitch in the bounce mode */
    near(find(m, 7, "bounce")->shape[1], 0.0, 1e-4, "bounce mode has no pitch");
    near(find(m, 7, "pitch")->shape[0], 0.0, 1e-4, "pitch mode has no bounce");
}

static void energy_decays(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system sys[4];
    fr_quarter_car q = { 400, 40, 21000, 150000, 1500, 0 };
    fr_pitch_plane p = { 1414.3, 1532.75, 1.32, 1.27, 34500, 41470, 0.3, 0.3 };
    assert_int_equal(fr_quarter_car_system(&q, &sys[0], NULL), FR_OK);
    assert_int_equal(fr_half_car_system(&c, &sys[1], NULL), FR_OK);
    assert_int_equal(fr_full_car_system(&c, &sys[2], NULL), FR_OK);
    assert_int_equal(fr_pitch_plane_system(&p, &sys[3], NULL), FR_OK);
    for (int k = 0; k < 4; k++) {
        double q0[FR_MDOF_MAX_DOF] = { 0 }, v0[FR_MDOF_MAX_DOF] = { 0 };
        for (int i = 0; i < sys[k].n; i++) {
            q0[i] = 0.01 * (i + 1) * (i % 2 ? -1 : 1);
            v0[i] = 0.05 * (i % 3 - 1);
        }
        enum { N = 4001 };
        double e[N];
        assert_int_equal(fr_response_free_energy(&sys[k], q0, v0, 0.001, N, e, NULL), FR_OK);
        assert_true(e[0] > 0.0);
        for (size_t i = 1; i < N; i++)
            assert_true(e[i] <= e[i - 1] * (1 + 1e-12));
        assert_true(e[N - 1] < 1e-3 * e[0]);
    }
}

static void full_car_discretisation_is_exact(void **state)
{
    (void)state;
    /* the 14-state full car (stiff wheel modes): a 10 ms grid and a 0.1 ms grid agree, so the
     * matrix exponential (GSL scaling and squaring) is exact to round-off at either step */
    fr_full_car c = seed002();
    fr_mdof_system s;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_OK);
    double q0[FR_MDOF_MAX_DOF] = { 0.02, 0.01, -0.01, 0.005, -0.004, 0.003, 0.0 };
    double v0[FR_MDOF_MAX_DOF] = { 0 };
    enum { NC = 101, NF = 10001 };
    double ec[NC], ef[NF];
    assert_int_equal(fr_response_free_energy(&s, q0, v0, 0.01, NC, ec, NULL), FR_OK);
    assert_int_equal(fr_response_free_energy(&s, q0, v0, 0.0001, NF, ef, NULL), FR_OK);
    for (size_t k = 0; k < NC; k++)
        near(ec[k], ef[100 * k], 1e-9 * ec[0], "energy on both grids");
}

static void bad_inputs(void **state)
{
    (void)state;
    fr_full_car c = seed002();
    fr_mdof_system s;
    fr_error err;
    c.pitch_inertia_kg_m2 = 0;
    fr_error_clear(&err);
    assert_int_equal(fr_full_car_system(&c, &s, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "pitch inertia"));
    c = seed002();
    c.cg_to_front_m = -0.1;
    fr_error_clear(&err);
    assert_int_equal(fr_half_car_system(&c, &s, &err), FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "inside the wheelbase"));
    c = seed002();
    c.unsprung_rear_kg = NAN;
    assert_int_equal(fr_full_car_system(&c, &s, NULL), FR_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(matrices_are_symmetric),
        cmocka_unit_test(dofs_have_their_kinds),
        cmocka_unit_test(modes_name_their_quantity),
        cmocka_unit_test(modes_have_kinds),
        cmocka_unit_test(seed002_modes),
        cmocka_unit_test(half_car_matches_full_car_in_phase_modes),
        cmocka_unit_test(uncoupled_full_car_splits),
        cmocka_unit_test(energy_decays),
        cmocka_unit_test(full_car_discretisation_is_exact),
        cmocka_unit_test(bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
