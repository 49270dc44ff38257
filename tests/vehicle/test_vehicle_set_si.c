/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fr_vehicle_set_si, the sweep's setter: on a loaded vehicle, a run of sets gives the vehicle
 * that fr_vehicle_set of the same words gives (every key's value, given or derived, and the
 * vehicle as a file), the same refusals with the same messages, and keys it gives up go back
 * to their defaults. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/strbuf.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

typedef struct set_case {
    const char *key;     /* as a user writes it */
    double value;        /* in unit */
    const char *unit;    /* "" for a bare number */
} set_case;

/* The same vehicle: every key's value (NaN where absent) and the INI text. */
static void assert_same_vehicle(const fr_vehicle *a, const fr_vehicle *b, const char *what)
{
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        double x = NAN, y = NAN;
        bool hx = fr_vehicle_value(a, key, &x), hy = fr_vehicle_value(b, key, &y);
        if (hx != hy || (hx && memcmp(&x, &y, sizeof x) != 0 && !(isnan(x) && isnan(y))))
            fail_msg("%s: %s is %.17g (%d) against %.17g (%d)", what, key, x, hx, y, hy);
        if (fr_vehicle_derived(a, key) != fr_vehicle_derived(b, key))
            fail_msg("%s: %s is derived in one vehicle only", what, key);
    }
    fr_strbuf ia = {0}, ib = {0};
    fr_error e = {0};
    assert_int_equal(fr_vehicle_write_ini(a, &ia, &e), FR_OK);
    assert_int_equal(fr_vehicle_write_ini(b, &ib, &e), FR_OK);
    if (strcmp(fr_strbuf_cstr(&ia), fr_strbuf_cstr(&ib)) != 0)
        fail_msg("%s: the vehicles write different files", what);
    fr_strbuf_free(&ia);
    fr_strbuf_free(&ib);
}

/* Apply cases in turn to one vehicle with fr_vehicle_set_si and to another with
 * fr_vehicle_set; compare after each. A refused set must be refused by both, alike. */
static void run_cases(const char *builtin, const set_case *cases, size_t n)
{
    fr_error e = {0};
    fr_vehicle *fast = fr_vehicle_load_builtin(builtin, &e);
    fr_vehicle *slow = fr_vehicle_load_builtin(builtin, &e);
    assert_non_null(fast);
    assert_non_null(slow);
    for (size_t i = 0; i < n; i++) {
        char written[96], words[256], what[320];
        snprintf(written, sizeof written, "%.17g %s", cases[i].value, cases[i].unit);
        snprintf(words, sizeof words, "%s=%s", cases[i].key, written);
        snprintf(what, sizeof what, "%s, step %zu (%s)", builtin, i, words);
        /* the SI value and unit the reader finds in the words */
        fr_vehicle_set_target t;
        assert_int_equal(fr_vehicle_set_target_of(slow, cases[i].key, &t, &e), FR_OK);
        double si;
        const fr_unit *unit = NULL;
        assert_int_equal(fr_quantity_parse(written, t.info->kind, &si, &unit, &e), FR_OK);
        fr_error ef = {0}, es = {0};
        fr_status sf = fr_vehicle_set_si(fast, cases[i].key, si, unit, written, &ef);
        fr_status ss = fr_vehicle_set(slow, words, &es);
        if (sf != ss || strcmp(ef.message, es.message) != 0)
            fail_msg("%s: set_si says %d '%s', set says %d '%s'", what, sf, ef.message, ss,
                     es.message);
        if (sf != FR_OK) { /* a refused set spoils the fast vehicle: start again */
            fr_vehicle_destroy(fast);
            fast = fr_vehicle_clone(slow);
            assert_non_null(fast);
        }
        assert_same_vehicle(fast, slow, what);
    }
    fr_vehicle_destroy(fast);
    fr_vehicle_destroy(slow);
}

static void same_as_set_on_every_builtin(void **state)
{
    (void)state;
    static const set_case cases[] = {
        {"front.ride_rate", 25, "kN/m"},
        {"rear.ride_rate", 31, "kN/m"},
        {"front.ride_rate", 18.5, "kN/m"},
        {"body.wheelbase", 2.9, "m"},
        {"body.cg_to_front", 1.1, "m"},
        {"body.sprung_mass", 900, "kg"},
        {"body.dynamic_index", 0.9, ""},
        {"front.tire_rate", 190, "kN/m"},
        {"front.spring_rate", 22, "kN/m"}, /* after ride_rate: replaces nothing, ride follows */
        {"front.ride_rate", 27, "kN/m"},   /* replaces spring_rate, which then follows */
        {"quarter.damping_ratio", 0.35, ""},
    };
    static const char *const builtins[] = {"jaguar", "course", "mustang", "clio", "sedan"};
    for (size_t b = 0; b < sizeof builtins / sizeof builtins[0]; b++)
        run_cases(builtins[b], cases, sizeof cases / sizeof cases[0]);
}

static void refusals_are_those_of_set(void **state)
{
    (void)state;
    static const set_case cases[] = {
        {"front.ride_rate", -5, "kN/m"},  /* must be greater than zero */
        {"front.ride_rate", 30, "kN/m"},
        {"body.cg_to_front", 7, "m"},     /* longer than the wheelbase */
        {"body.wheelbase", 2.6, "m"},
        {"quarter.damping_ratio", 2.5, ""}, /* outside [0, 2) */
        {"body.sprung_mass", 1200, "kg"},
    };
    run_cases("jaguar", cases, sizeof cases / sizeof cases[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_as_set_on_every_builtin),
        cmocka_unit_test(refusals_are_those_of_set),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
