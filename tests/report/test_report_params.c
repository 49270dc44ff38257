/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Table 1 (vehicle parameters) lists the key-table defaults the models use for a file that
 * does not give them, marked as defaults: a car without geometry sees its 0.30 m wheel radius
 * (the imbalance figure's rolling radius) and its 0.5 m c.g. height there, not only in the
 * figures. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "flatride/mustache.h"
#include "flatride/vehicle.h"
#include "report_private.h"

static const char bare_ini[] = "[vehicle]\nname = bare\nunits = si\n"
                               "[body]\nsprung_mass = 1200 kg\npitch_inertia = 1800 kg*m^2\n"
                               "cg_to_front = 1.2 m\ncg_to_rear = 1.4 m\n"
                               "[front]\nride_rate = 36000 N/m\ntire_rate = 200000 N/m\n"
                               "unsprung_mass = 40 kg\ndamper = 1500 N*s/m\n"
                               "[rear]\nride_rate = 40000 N/m\ntire_rate = 200000 N/m\n"
                               "unsprung_mass = 40 kg\ndamper = 1500 N*s/m\n";

/* The row of section.name: its value and source cells, false when the table has none. */
static bool row_of(const fr_mval *t, const char *section, const char *name, const char **value,
                   const char **source)
{
    const fr_mval *rows = fr_mval_get(t, "rows");
    for (size_t i = 0; i < fr_mval_length(rows); i++) {
        const fr_mval *cells = fr_mval_get(fr_mval_item(rows, i), "cells");
        if (strcmp(fr_mval_str(fr_mval_get(fr_mval_item(cells, 0), "text")), section) == 0 &&
            strcmp(fr_mval_str(fr_mval_get(fr_mval_item(cells, 1), "text")), name) == 0) {
            *value = fr_mval_str(fr_mval_get(fr_mval_item(cells, 2), "text"));
            *source = fr_mval_str(fr_mval_get(fr_mval_item(cells, 3), "text"));
            return true;
        }
    }
    return false;
}

static void defaults_used_are_listed(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(bare_ini, strlen(bare_ini), "bare.ini", &err);
    assert_non_null(v);
    fr_mval *t = rp_params_table(v);
    const char *value = NULL, *source = NULL;
    assert_true(row_of(t, "geometry", "wheel_radius", &value, &source));
    assert_string_equal(value, "300 mm");
    assert_string_equal(source, "default (not in the file)");
    assert_true(row_of(t, "body", "cg_height", &value, &source));
    assert_string_equal(value, "500 mm");
    assert_string_equal(source, "default (not in the file)");
    /* given keys stay given; study conditions are not vehicle parameters */
    assert_true(row_of(t, "body", "cg_to_front", &value, &source));
    assert_string_equal(source, "given");
    assert_false(row_of(t, "study", "speed", &value, &source));
    /* a damper given replaces the 0.3 damping-ratio default: no default row claims it */
    assert_false(row_of(t, "front", "damping_ratio", &value, &source) &&
                 strcmp(source, "default (not in the file)") == 0);
    fr_mval_destroy(t);
    fr_vehicle_destroy(v);
}

/* A length keeps the display unit it was written in whatever its spelling: "0.8 metres" and
 * "0.8m" are in m as "0.8 m" is (not 800 mm, "given as 0.8m"); a unit that is no display unit
 * (cm) leaves the scale rule to choose. */
static void written_unit_not_text(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(bare_ini, strlen(bare_ini), "bare.ini", &err);
    assert_non_null(v);
    assert_int_equal(fr_vehicle_set(v, "body.cg_height=0.8 metres", &err), FR_OK);
    assert_int_equal(fr_vehicle_set(v, "body.cg_to_front=0.9m", &err), FR_OK);
    assert_int_equal(fr_vehicle_set(v, "body.cg_to_rear=140 cm", &err), FR_OK);
    fr_mval *t = rp_params_table(v);
    const char *value = NULL, *source = NULL;
    assert_true(row_of(t, "body", "cg_height", &value, &source));
    assert_string_equal(value, "0.8 m");
    assert_true(row_of(t, "body", "cg_to_front", &value, &source));
    assert_string_equal(value, "0.9 m");
    assert_string_equal(source, "given");
    assert_true(row_of(t, "body", "cg_to_rear", &value, &source));
    assert_string_equal(value, "1.4 m");
    fr_mval_destroy(t);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults_used_are_listed),
        cmocka_unit_test(written_unit_not_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
