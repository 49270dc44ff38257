/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The review profile's texts are composed without the course's references (flatride/title.h)
 * instead of having them cut out afterwards: the review cites no slide or seed, the course
 * profile still does, and the vehicle's own text is never edited. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/fileio.h"
#include "flatride/report.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

#define TEMPLATES FLATRIDE_SOURCE_DIR "/templates"
#define FONTS FLATRIDE_STAGE_DATA_DIR "/fonts"

static char *report_html(const fr_vehicle *v, fr_report_profile profile, const char *sections,
                         const char *dir)
{
    fr_error err = {0};
    fr_report_options o = {.vehicle = v, .templates_dir = TEMPLATES, .fonts_dir = FONTS,
                           .output_dir = dir, .quiet = true, .profile = profile,
                           .sections = sections};
    if (fr_report_build(&o, &err) != FR_OK)
        fail_msg("report %s: %s", dir, err.message);
    char path[256], *text = NULL;
    size_t len = 0;
    snprintf(path, sizeof path, "%s/index.html", dir);
    if (fr_file_read(path, 64u << 20, &text, &len, &err) != FR_OK)
        fail_msg("%s", err.message);
    return text;
}

/* The course car's sections with a slide in their texts: figure summaries, table titles and
 * rows, the worked example, the guideline's sources. */
static void review_cites_no_course(void **state)
{
    (void)state;
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_load_builtin("course", &err);
    assert_non_null(v);
    static const char sections[] = "quarter,shock,trans";
    char *course = report_html(v, FR_REPORT_PROFILE_COURSE, sections, "out/test-titles-course");
    char *review = report_html(v, FR_REPORT_PROFILE_REVIEW, sections, "out/test-titles-review");
    /* each cited in the course profile and in no form in the review */
    static const char *const cited[] = {
        "(slides 23-25)", "(slide 53)", "(slides 57-58)", "(seed 001)", "(slide 20)",
        "(1-DOF body, slide 10)",
    };
    for (size_t i = 0; i < sizeof cited / sizeof cited[0]; i++)
        if (!strstr(course, cited[i]))
            fail_msg("the course profile does not cite %s", cited[i]);
    static const char *const any[] = {"(slide", "slide 10", "(seed 0", "slides 2", "slide 5"};
    for (size_t i = 0; i < sizeof any / sizeof any[0]; i++) {
        const char *at = strstr(review, any[i]);
        if (at)
            fail_msg("the review cites the course: ...%.60s...", at > review + 40 ? at - 40 : at);
    }
    /* the words stay: composed without the reference, not cut */
    assert_non_null(strstr(review, "Road shock for a step"));
    assert_non_null(strstr(review, "Design rules on the spring rate ks (1-DOF body)"));
    assert_non_null(strstr(review, "no maximum; the ride chapter asks for about a fifth above "
                                   "this limit, the low-mass-vehicle thesis up to a fifth above"));
    free(course);
    free(review);
    fr_vehicle_destroy(v);
}

/* A vehicle's own title that reads like a reference is the vehicle's: the review prints it
 * as written (it used to lose " (seed 7 build)" with the course references). */
static void review_keeps_vehicle_text(void **state)
{
    (void)state;
    static const char ini[] = "[vehicle]\nname = proto\ntitle = Prototype (seed 7 build)\n"
                              "units = si\n[quarter]\nsprung_mass = 300 kg\n"
                              "unsprung_mass = 40 kg\nspring_rate = 20 kN/m\n"
                              "tire_rate = 200 kN/m\ndamping = 1500 N*s/m\n";
    fr_error err = {0};
    fr_vehicle *v = fr_vehicle_parse(ini, strlen(ini), "proto.ini", &err);
    assert_non_null(v);
    char *review = report_html(v, FR_REPORT_PROFILE_REVIEW, "trans", "out/test-titles-proto");
    const char *alt = strstr(review, "alt=\"Figure 1: ");
    assert_non_null(alt);
    const char *end = strchr(alt + 5, '"');
    assert_non_null(end);
    if (!strstr(alt, " for Prototype (seed 7 build)\"") ||
        strstr(alt, " for Prototype (seed 7 build)\"") > end)
        fail_msg("the vehicle's title was edited: %.*s", (int)(end - alt + 1), alt);
    free(review);
    fr_vehicle_destroy(v);
}

int main(void)
{
    fr_error err = {0};
    fr_mkdir_p("out", &err);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(review_cites_no_course),
        cmocka_unit_test(review_keeps_vehicle_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
