/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A request for scalars only (a sweep's point): every item gives the scalars, in the same
 * order with the same values, units and descriptions, as the full dataset; bounce-pitch then
 * skips its notes and its table. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/dataset.h"
#include "flatride/figures.h"
#include "flatride/pipeline.h"
#include "flatride/vehicle.h"

static fr_dataset *produce(const fr_figure_def *def, const fr_vehicle *v, bool scalars_only)
{
    fr_item_request req = {.def = def, .vehicle = v, .scalars_only = scalars_only};
    fr_dataset *data = NULL;
    fr_error e = {0};
    if (fr_item_produce(NULL, &req, NULL, &data, NULL, NULL, NULL, &e) != FR_OK)
        return NULL;
    return data;
}

static void same_scalars_for_every_item(void **state)
{
    (void)state;
    fr_error e = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("jaguar", &e);
    assert_non_null(v);
    size_t compared = 0;
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *def = fr_catalogue_at(i);
        fr_dataset *full = produce(def, v, false), *only = produce(def, v, true);
        assert_true((full == NULL) == (only == NULL));
        if (!full)
            continue;
        assert_int_equal(fr_dataset_scalar_count(only), fr_dataset_scalar_count(full));
        for (size_t k = 0; k < fr_dataset_scalar_count(full); k++) {
            fr_scalar_view a = fr_dataset_scalar_at(full, k), b = fr_dataset_scalar_at(only, k);
            assert_string_equal(a.key, b.key);
            assert_memory_equal(&a.value, &b.value, sizeof a.value);
            assert_string_equal(a.unit, b.unit);
            assert_string_equal(a.description ? a.description : "",
                                b.description ? b.description : "");
        }
        if (strcmp(def->name, "bounce-pitch") == 0) {
            assert_true(fr_dataset_table_count(full) > 0);
            assert_int_equal(fr_dataset_table_count(only), 0);
        }
        compared++;
        fr_dataset_destroy(full);
        fr_dataset_destroy(only);
    }
    assert_true(compared > 10);
    fr_vehicle_destroy(v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_scalars_for_every_item),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
