/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report's plan is derived from the catalogue: every entry's place names a section the
 * report has (not the parameters section, which is the vehicle's own table), no two entries of
 * one section share an order, and only the benchmark and showcase entries stay out. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "flatride/figures.h"
#include "flatride/report.h"

static bool section_known(const char *id)
{
    for (const char *const *s = fr_report_section_ids(); *s; s++)
        if (strcmp(*s, id) == 0)
            return true;
    return false;
}

static void test_every_place_resolves(void **state)
{
    (void)state;
    assert_true(section_known("trans"));
    assert_false(section_known("road-shock")); /* an item name is not a section */
    size_t placed = 0;
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        if (d->not_in_report || !d->report.section)
            continue;
        if (!section_known(d->report.section) || strcmp(d->report.section, "params") == 0)
            fail_msg("%s: report section '%s' is not a section of the report", d->name,
                     d->report.section);
        for (size_t j = 0; j < i; j++) {
            const fr_figure_def *e = fr_catalogue_at(j);
            if (!e->not_in_report && e->report.section &&
                strcmp(e->report.section, d->report.section) == 0 &&
                e->report.order == d->report.order)
                fail_msg("%s and %s share place %d of section %s", e->name, d->name,
                         d->report.order, d->report.section);
        }
        placed++;
    }
    assert_true(placed >= 20);
}

static void test_only_benchmark_and_showcase_stay_out(void **state)
{
    (void)state;
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        bool out = strcmp(d->name, "bench-gain") == 0 || strcmp(d->name, "demo") == 0;
        if (d->not_in_report != out)
            fail_msg("%s: not_in_report is %d", d->name, (int)d->not_in_report);
        /* every report item has a section of its own (Further figures is for none today) */
        if (!out && !d->report.section)
            fail_msg("%s has no report section", d->name);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_place_resolves),
        cmocka_unit_test(test_only_benchmark_and_showcase_stay_out),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
