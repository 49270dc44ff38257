/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The quantity list (flatride/quantity_list.h): every id is a snake_case key that ends in the
 * suffix its SI unit asks for, ids are unique, every descriptor says what it is; members and
 * their keys; unknown ids are refused at run time. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "flatride/dataset.h"
#include "flatride/quantity.h"

static bool snake_case(const char *s)
{
    if (!(s[0] >= 'a' && s[0] <= 'z'))
        return false;
    for (const char *p = s; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return false;
    return true;
}

static bool ends_with(const char *s, const char *tail)
{
    size_t ls = strlen(s), lt = strlen(tail);
    return ls >= lt && strcmp(s + ls - lt, tail) == 0;
}

/* The key suffix an SI unit asks for ("" for those whose keys carry no unit). */
static const char *suffix_of_unit(const char *si)
{
    static const struct {
        const char *si, *suffix;
    } k[] = {
        {"Hz", "_hz"},          {"m", "_m"},        {"s", "_s"},        {"N", "_n"},
        {"kg", "_kg"},          {"m/s", "_m_per_s"}, {"m/s^2", "_m_per_s2"}, {"N/m", "_n_per_m"},
        {"N*s/m", "_n_s_per_m"}, {"rad", "_rad"},    {"m^2", "_m2"},     {"m^3", "_m3"},
        {"1/s^2", "_per_s2"},   {"cycle/m", "_cycle_per_m"}, {"m/cycle", "_m_per_cycle"},
        {"kg*m^2", "_kg_m2"},    {"deg", "_deg"},   {"(m/s^2)^2/Hz", "_m2_per_s3"},
        {"1/s", "_per_s"},      {"cpm", "_cpm"},    {"%", "_pct"},
    };
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
        if (strcmp(k[i].si, si) == 0)
            return k[i].suffix;
    return NULL;
}

static void test_every_descriptor(void **state)
{
    (void)state;
    size_t n = fr_quantity_count();
    assert_true(n > 200);
    assert_null(fr_quantity_at(n));
    for (size_t i = 0; i < n; i++) {
        const fr_quantity *q = fr_quantity_at(i);
        assert_non_null(q);
        if (!snake_case(q->id))
            fail_msg("quantity '%s': id is not snake_case", q->id);
        assert_true(strncmp(q->id, q->stem, strlen(q->stem)) == 0);
        assert_string_equal(q->id + strlen(q->stem), q->unit_suffix);
        const char *want = suffix_of_unit(q->si_unit);
        if (want && !ends_with(q->id, want))
            fail_msg("quantity '%s' (%s): id should end in %s", q->id, q->si_unit, want);
        if (!want && strcmp(q->si_unit, "1") != 0)
            fail_msg("quantity '%s': unknown SI unit '%s'", q->id, q->si_unit);
        if ((q->kind == FR_QK_WEIGHT || q->kind == FR_QK_FORCE) && strcmp(q->si_unit, "N") != 0)
            fail_msg("quantity '%s': a force or weight in %s", q->id, q->si_unit);
        if (!q->meaning[0] || !q->short_name[0])
            fail_msg("quantity '%s': says nothing about itself", q->id);
        for (size_t j = 0; j < i; j++)
            if (strcmp(fr_quantity_at(j)->id, q->id) == 0)
                fail_msg("quantity '%s' twice", q->id);
        assert_ptr_equal(fr_quantity_find(q->id), q);
    }
    assert_null(fr_quantity_find("no_such_quantity_hz"));
    assert_int_equal(FR_Q_sprung_weight_n.kind, FR_QK_WEIGHT);
    assert_int_equal(FR_Q_quarter_tire_load_max_n.kind, FR_QK_FORCE);
    assert_true(FR_Q_wheelbase_m.flags & FR_QF_BODY_SCALE);
    assert_false(FR_Q_static_deflection_m.flags & FR_QF_BODY_SCALE);
}

static void test_members(void **state)
{
    (void)state;
    char key[64];
    fr_quantity_member_key(&FR_Q_rms_accel_m_per_s2, 3, key, sizeof key);
    assert_string_equal(key, "rms_accel_3_m_per_s2");
    fr_quantity_member_key(&FR_Q_iso_rms_m_per_s2, 2, key, sizeof key);
    assert_string_equal(key, "iso_2_rms_m_per_s2");

    fr_dataset *ds = fr_dataset_create("gain", "course");
    assert_int_equal(fr_dataset_add_member(ds, &FR_Q_hop_freq_exact_hz, 2, 10.5, "curve 2"),
                     FR_OK);
    assert_int_equal(fr_dataset_add_member_key(ds, &FR_Q_iso_gd_n0_m3, "iso_c_gd_n0_m3",
                                               "ISO class C", 2.56e-4, NULL), FR_OK);
    fr_scalar_view s = fr_dataset_scalar_at(ds, 0);
    assert_string_equal(s.key, "hop_freq_exact_2_hz");
    assert_string_equal(s.unit, "Hz");
    assert_int_equal(s.index, 2);
    assert_ptr_equal(s.q, &FR_Q_hop_freq_exact_hz);
    double v = 0;
    assert_true(fr_dataset_member_find(ds, &FR_Q_hop_freq_exact_hz, 2, &v) && v == 10.5);
    assert_false(fr_dataset_scalar_find(ds, &FR_Q_hop_freq_exact_hz, &v)); /* not its own */
    s = fr_dataset_scalar_at(ds, 1);
    assert_string_equal(s.member, "ISO class C");
    assert_int_equal(s.index, 0);
    assert_int_equal(fr_dataset_error(ds)->status, FR_OK);
    /* a key that does not end in the quantity's suffix is no member of it */
    assert_int_equal(fr_dataset_add_member_key(ds, &FR_Q_iso_gd_n0_m3, "iso_c_gd_n0_hz", NULL,
                                               1.0, NULL), FR_ERR_USAGE);
    fr_dataset_destroy(ds);

    ds = fr_dataset_create("step-quarter", "sedan");
    assert_int_equal(fr_dataset_add_scalar_id(ds, "quarter_travel_min_m", -0.05, NULL), FR_OK);
    assert_ptr_equal(fr_dataset_scalar_at(ds, 0).q, &FR_Q_quarter_travel_min_m);
    /* a composed key that names no quantity fails the dataset */
    assert_int_equal(fr_dataset_add_scalar_id(ds, "quarter_travel_mni_m", 1.0, NULL), FR_ERR_USAGE);
    assert_int_equal(fr_dataset_error(ds)->status, FR_ERR_USAGE);
    assert_non_null(strstr(fr_dataset_error(ds)->message, "quarter_travel_mni_m"));
    fr_dataset_destroy(ds);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_descriptor),
        cmocka_unit_test(test_members),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
