/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every catalogue item for every built-in vehicle and the degenerate test vehicles
 * (tests/vehicles/:  an uncoupled car, a dynamic-index-1 car, and both at once), exported
 * as CSV and as JSON: no export may carry "nan" or "inf" as text (CSV has empty cells, JSON
 * null, table display texts words), whatever the item or the car. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/strbuf.h"
#include "flatride/vehicle.h"

/* The first "nan" or "inf" standing as a word of its own (not "infinity", "information"), or
 * NULL. Case is ignored. */
static const char *nonfinite_word(const char *s)
{
    for (const char *p = s; *p; p++) {
        size_t n = 0;
        if (strncasecmp(p, "nan", 3) == 0 || strncasecmp(p, "inf", 3) == 0)
            n = 3;
        if (!n)
            continue;
        bool left = p == s || !isalnum((unsigned char)p[-1]);
        bool right = !isalnum((unsigned char)p[n]);
        if (left && right)
            return p;
    }
    return NULL;
}

static void word_finder_itself(void **state)
{
    (void)state;
    assert_non_null(nonfinite_word("1,nan,2"));
    assert_non_null(nonfinite_word("x = -inf ft"));
    assert_non_null(nonfinite_word("NaN"));
    assert_null(nonfinite_word("at infinity, information, nanometre, Infinite"));
}

static int checked; /* items exported, so that an empty catalogue cannot pass */
static int failures; /* all of them are listed before the test fails */

static void export_all(fr_vehicle *v, const char *vehicle_name)
{
    fr_strbuf csv = { 0 }, json = { 0 };
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        fr_error err;
        fr_error_clear(&err);
        if (d->applies && d->applies(v, &err) != FR_OK)
            continue; /* left out with a reason: nothing is exported */
        fr_dataset *ds = fr_dataset_create(d->name, vehicle_name);
        assert_non_null(ds);
        fr_figure_request req = { .vehicle = v, .width_lpx = d->width_lpx,
                                  .height_lpx = d->height_lpx, .scale = 1.0 };
        fr_chart *c = NULL;
        fr_status st = d->build(&req, &c, ds, &err);
        fr_chart_destroy(c);
        if (st != FR_OK) {
            print_error("%s / %s: %s\n", d->name, vehicle_name, err.message);
            failures++;
            fr_dataset_destroy(ds);
            continue;
        }
        fr_strbuf_reset(&csv);
        fr_strbuf_reset(&json);
        assert_int_equal(fr_dataset_write_csv(ds, &csv, &err), FR_OK);
        assert_int_equal(fr_dataset_write_json(ds, &json, &err), FR_OK);
        const char *bad_csv = nonfinite_word(fr_strbuf_cstr(&csv));
        const char *bad_json = nonfinite_word(fr_strbuf_cstr(&json));
        if (bad_csv || bad_json) {
            const char *at = bad_csv ? bad_csv : bad_json;
            print_error("%s / %s %s: non-finite text near '%.60s'\n", d->name, vehicle_name,
                        bad_csv ? "CSV" : "JSON", at > fr_strbuf_cstr(bad_csv ? &csv : &json) + 30
                                                      ? at - 30
                                                      : at);
            failures++;
        }
        checked++;
        fr_dataset_destroy(ds);
    }
    fr_strbuf_free(&csv);
    fr_strbuf_free(&json);
}

static void builtin_vehicles(void **state)
{
    (void)state;
    checked = failures = 0;
    for (size_t b = 0; b < fr_builtin_count(); b++) {
        const char *name = fr_builtin_at(b)->name;
        fr_error err;
        fr_error_clear(&err);
        fr_vehicle *v = fr_vehicle_load_builtin(name, &err);
        assert_non_null(v);
        export_all(v, name);
        fr_vehicle_destroy(v);
    }
    assert_int_equal(failures, 0);
    assert_true(checked > 100);
}

/* The test vehicles, and the uncoupled car at dynamic index 1 (degenerate modes). */
static void degenerate_vehicles(void **state)
{
    (void)state;
    const char *src = getenv("FLATRIDE_SOURCE_DIR");
    assert_non_null(src);
    static const struct { const char *file, *set; } cases[] = {
        { "uncoupled.ini", NULL },
        { "uncoupled.ini", "dynamic_index=1" },
        { "di_one.ini", NULL },
        { "di_one.ini", "cg_to_front=4.25 ft" },
    };
    checked = failures = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/tests/vehicles/%s", src, cases[k].file);
        fr_error err;
        fr_error_clear(&err);
        fr_vehicle *v = fr_vehicle_load_file(path, &err);
        if (!v) {
            print_error("%s\n", err.message);
            fail();
        }
        if (cases[k].set) {
            assert_int_equal(fr_vehicle_set(v, cases[k].set, &err), FR_OK);
            if (strncmp(cases[k].set, "cg_to_front", 11) == 0)
                assert_int_equal(fr_vehicle_set(v, "cg_to_rear=4.25 ft", &err), FR_OK);
        }
        export_all(v, cases[k].file);
        fr_vehicle_destroy(v);
    }
    assert_int_equal(failures, 0);
    assert_true(checked > 40);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(word_finder_itself),
        cmocka_unit_test(builtin_vehicles),
        cmocka_unit_test(degenerate_vehicles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
