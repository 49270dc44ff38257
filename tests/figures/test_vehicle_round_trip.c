/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Vehicle files written by flatride read back as the same vehicle, for every built-in:
 * the text `flatride vehicle show NAME` prints, loaded as a file, writes (fr_vehicle_write_ini,
 * the writer of report's vehicle file) the same bytes as the built-in itself; that file read
 * back writes the same bytes again; and every data export of every catalogue item (CSV and
 * JSON) of the vehicle read back from the written file is byte for byte the built-in's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/chart.h"
#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/strbuf.h"
#include "flatride/vehicle.h"

static char *written(const fr_vehicle *v)
{
    fr_strbuf sb = {0};
    assert_int_equal(fr_vehicle_write_ini(v, &sb, NULL), FR_OK);
    return fr_strbuf_take(&sb);
}

static fr_vehicle *read_text(const char *text, const char *source)
{
    fr_error err;
    fr_error_clear(&err);
    fr_vehicle *v = fr_vehicle_parse(text, strlen(text), source, &err);
    if (!v)
        fail_msg("%s does not read back: %s", source, err.message);
    return v;
}

/* Item d's CSV and JSON for v into csv and json (empty when d does not apply). */
static void exports(const fr_figure_def *d, const fr_vehicle *v, fr_strbuf *csv, fr_strbuf *json)
{
    fr_strbuf_reset(csv);
    fr_strbuf_reset(json);
    fr_error err;
    fr_error_clear(&err);
    if (d->applies && d->applies(v, &err) != FR_OK) {
        fr_strbuf_append(csv, err.message);
        return;
    }
    fr_dataset *ds = fr_dataset_create(d->name, "vehicle");
    assert_non_null(ds);
    fr_figure_request req = {.vehicle = v, .width_lpx = d->width_lpx,
                             .height_lpx = d->height_lpx, .scale = 1.0};
    fr_chart *c = NULL;
    fr_status st = d->build(&req, &c, ds, &err);
    fr_chart_destroy(c);
    if (st == FR_OK) {
        assert_int_equal(fr_dataset_write_csv(ds, csv, &err), FR_OK);
        assert_int_equal(fr_dataset_write_json(ds, json, &err), FR_OK);
    } else {
        fr_strbuf_append(csv, err.message);
    }
    fr_dataset_destroy(ds);
}

static void every_builtin_round_trips(void **state)
{
    (void)state;
    int compared = 0;
    fr_strbuf csv_a = {0}, json_a = {0}, csv_b = {0}, json_b = {0};
    for (size_t i = 0; i < fr_builtin_count(); i++) {
        const fr_builtin *b = fr_builtin_at(i);
        fr_vehicle *builtin = fr_vehicle_load_builtin(b->name, NULL);
        assert_non_null(builtin);
        fr_vehicle *shown = read_text(b->text, "shown.ini");
        char *w_builtin = written(builtin), *w_shown = written(shown);
        if (strcmp(w_builtin, w_shown) != 0)
            fail_msg("%s: the shown file writes other bytes than the built-in", b->name);
        fr_vehicle *again = read_text(w_shown, "written.ini");
        char *w_again = written(again);
        if (strcmp(w_shown, w_again) != 0)
            fail_msg("%s: write, read back, write again: other bytes", b->name);
        for (size_t k = 0; k < fr_catalogue_count(); k++) {
            const fr_figure_def *d = fr_catalogue_at(k);
            exports(d, builtin, &csv_a, &json_a);
            exports(d, again, &csv_b, &json_b);
            if (strcmp(fr_strbuf_cstr(&csv_a), fr_strbuf_cstr(&csv_b)) != 0 ||
                strcmp(fr_strbuf_cstr(&json_a), fr_strbuf_cstr(&json_b)) != 0)
                fail_msg("%s / %s: the data of the written file differ from the built-in's",
                         d->name, b->name);
            compared += fr_strbuf_cstr(&json_a)[0] != '\0';
        }
        free(w_builtin);
        free(w_shown);
        free(w_again);
        fr_vehicle_destroy(builtin);
        fr_vehicle_destroy(shown);
        fr_vehicle_destroy(again);
    }
    fr_strbuf_free(&csv_a);
    fr_strbuf_free(&json_a);
    fr_strbuf_free(&csv_b);
    fr_strbuf_free(&json_b);
    /* every built-in has data to compare: an empty catalogue cannot pass */
    assert_true(compared > (int)fr_builtin_count() * 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_builtin_round_trips),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
