/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A comparison figure's title names every vehicle compared, in the place the figure's title
 * names its one vehicle, whatever the vehicles are called: the title is composed from its
 * fields (flatride/title.h), not cut out of the first vehicle's drawn title. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/draw.h"
#include "flatride/figures.h"
#include "flatride/image.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/strbuf.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

/* Every text the figure draws, one line each. */
static void collect_texts(void *ctx, const fr_drawlist *dl)
{
    fr_strbuf *sb = ctx;
    for (size_t i = 0; i < fr_drawlist_count(dl); i++) {
        fr_draw_cmd c = fr_drawlist_get(dl, i);
        if (c.kind == FR_DRAW_TEXT && c.text) {
            fr_strbuf_append(sb, c.text);
            fr_strbuf_append_char(sb, '\n');
        }
    }
}

static fr_vehicle *quarter_car(const char *name, const char *title)
{
    char ini[512];
    snprintf(ini, sizeof ini,
             "[vehicle]\nname = %s\ntitle = %s\nunits = si\n[quarter]\nsprung_mass = 300 kg\n"
             "unsprung_mass = 40 kg\nspring_rate = 20 kN/m\ntire_rate = 200 kN/m\n"
             "damping = 1500 N*s/m\n",
             name, title);
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(ini, strlen(ini), "compare.ini", &err);
    if (!v)
        fail_msg("%s", err.message);
    return v;
}

/* The drawn texts of figure `name` compared for the two vehicles (NULL when no renderer). */
static char *compare_texts(const char *name, const fr_vehicle *a, const fr_vehicle *b)
{
    fr_error err = {0};
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &err);
    if (!r)
        return NULL;
    fr_image *img = fr_image_create(16, 16, &err);
    assert_non_null(img);
    fr_strbuf texts = {0};
    fr_item_request rq = {.def = fr_catalogue_find(name), .on_drawlist = collect_texts,
                          .on_drawlist_ctx = &texts};
    assert_non_null(rq.def);
    const fr_vehicle *vs[2] = {a, b};
    const char *names[2] = {fr_vehicle_title(a), fr_vehicle_title(b)};
    fr_dataset *data[2] = {NULL, NULL};
    bool overlaid = false;
    if (fr_item_produce_compare(r, &rq, vs, names, 2, img, data, &overlaid, NULL, NULL, &err) !=
        FR_OK)
        fail_msg("%s: %s", name, err.message);
    assert_true(overlaid);
    for (int i = 0; i < 2; i++)
        fr_dataset_destroy(data[i]);
    fr_image_destroy(img);
    fr_renderer_destroy(r);
    assert_false(texts.failed);
    return fr_strbuf_take(&texts);
}

/* "Quarter-car transmissibility: A (zeta = ...)": the vehicle after the words, its damping
 * ratio said of it alone. A base called "Quarter" (a word of the title itself) and a
 * candidate: the title names both and keeps the figure's words whole. */
static void vehicle_after_the_words(void **state)
{
    (void)state;
    fr_vehicle *a = quarter_car("base", "Quarter");
    fr_vehicle *b = quarter_car("cand", "Candidate car");
    char *texts = compare_texts("gain", a, b);
    if (!texts) {
        fr_vehicle_destroy(a);
        fr_vehicle_destroy(b);
        skip();
    }
    if (!strstr(texts, "Quarter-car transmissibility: Quarter vs Candidate car\n"))
        fail_msg("title does not name both vehicles; drawn texts:\n%s", texts);
    assert_null(strstr(texts, "\xce\xb6 = ")); /* one vehicle's damping ratio is not both's */
    free(texts);
    fr_vehicle_destroy(a);
    fr_vehicle_destroy(b);
}

/* "Road gain vs damping ratio: A": a base called "Road", the title's first word. */
static void vehicle_named_like_the_words(void **state)
{
    (void)state;
    fr_vehicle *a = quarter_car("base", "Road");
    fr_vehicle *b = quarter_car("cand", "Road B");
    char *texts = compare_texts("gain-damping", a, b);
    if (!texts) {
        fr_vehicle_destroy(a);
        fr_vehicle_destroy(b);
        skip();
    }
    if (!strstr(texts, "Road gain vs damping ratio: Road vs Road B\n"))
        fail_msg("title does not name both vehicles once; drawn texts:\n%s", texts);
    free(texts);
    fr_vehicle_destroy(a);
    fr_vehicle_destroy(b);
}

/* "A: quarter car over a road step": the vehicle before the words moves after them. */
static void vehicle_before_the_words(void **state)
{
    (void)state;
    fr_vehicle *a = quarter_car("base", "Car");
    fr_vehicle *b = quarter_car("cand", "Car B");
    char *texts = compare_texts("step-quarter", a, b);
    if (!texts) {
        fr_vehicle_destroy(a);
        fr_vehicle_destroy(b);
        skip();
    }
    const char *title = strstr(texts, "quarter car over a ");
    if (!title || title != texts || !strstr(title, ": Car vs Car B\n") ||
        strchr(title, '\n') < strstr(title, ": Car vs Car B\n"))
        fail_msg("title does not name both vehicles after its words; drawn texts:\n%s", texts);
    free(texts);
    fr_vehicle_destroy(a);
    fr_vehicle_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(vehicle_after_the_words),
        cmocka_unit_test(vehicle_named_like_the_words),
        cmocka_unit_test(vehicle_before_the_words),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
