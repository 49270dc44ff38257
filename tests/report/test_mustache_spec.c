/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every case of the official Mustache spec (../shared/mustache-spec, lambdas excluded). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "flatride/fileio.h"
#include "flatride/mustache.h"
#include "flatride_config.h"

#define SPEC_DIR FLATRIDE_SOURCE_DIR "/../shared/mustache-spec"

static const char *const spec_files[] = {"comments", "delimiters", "interpolation",
                                         "inverted", "partials", "sections"};

static fr_mval *from_json(const cJSON *j)
{
    if (cJSON_IsNull(j))
        return fr_mval_null();
    if (cJSON_IsBool(j))
        return fr_mval_bool(cJSON_IsTrue(j));
    if (cJSON_IsNumber(j))
        return fr_mval_number(j->valuedouble);
    if (cJSON_IsString(j))
        return fr_mval_string(j->valuestring);
    if (cJSON_IsArray(j)) {
        fr_mval *l = fr_mval_list();
        const cJSON *it;
        cJSON_ArrayForEach(it, j) fr_mval_append(l, from_json(it));
        return l;
    }
    fr_mval *o = fr_mval_object();
    const cJSON *it;
    cJSON_ArrayForEach(it, j) fr_mval_set(o, it->string, from_json(it));
    return o;
}

/* Partials from the case's "partials" object. */
static fr_status map_loader(void *user, const char *name, char **text_out, fr_error *err)
{
    (void)err;
    const cJSON *p = cJSON_GetObjectItemCaseSensitive((const cJSON *)user, name);
    if (!cJSON_IsString(p))
        return FR_ERR_NOT_FOUND;
    *text_out = strdup(p->valuestring);
    return *text_out ? FR_OK : FR_ERR_NOMEM;
}

static void test_spec(void **state)
{
    (void)state;
    struct stat sb;
    if (stat(SPEC_DIR, &sb) != 0) {
        fprintf(stderr, "skipping: Mustache spec not found at %s (../shared is absent)\n", SPEC_DIR);
        skip();
    }
    int total = 0, failed = 0;
    for (size_t f = 0; f < sizeof spec_files / sizeof spec_files[0]; f++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s.json", SPEC_DIR, spec_files[f]);
        char *text = NULL;
        size_t len = 0;
        fr_error err = {0};
        assert_int_equal(fr_file_read(path, 1 << 22, &text, &len, &err), FR_OK);
        cJSON *doc = cJSON_Parse(text);
        free(text);
        assert_non_null(doc);
        const cJSON *test;
        cJSON_ArrayForEach(test, cJSON_GetObjectItemCaseSensitive(doc, "tests"))
        {
            const char *name = cJSON_GetObjectItemCaseSensitive(test, "name")->valuestring;
            const char *tpl = cJSON_GetObjectItemCaseSensitive(test, "template")->valuestring;
            const char *want = cJSON_GetObjectItemCaseSensitive(test, "expected")->valuestring;
            fr_mval *data = from_json(cJSON_GetObjectItemCaseSensitive(test, "data"));
            assert_false(fr_mval_failed(data));
            cJSON *partials = cJSON_GetObjectItemCaseSensitive(test, "partials");
            fr_mustache_loader loader = {map_loader, partials};
            fr_strbuf out = {0};
            fr_error rerr = {0};
            fr_status st = fr_mustache_render(name, tpl, data, partials ? &loader : NULL, &out,
                                              &rerr);
            total++;
            if (st != FR_OK || strcmp(fr_strbuf_cstr(&out), want) != 0) {
                failed++;
                fprintf(stderr, "FAIL %s / %s: status %s %s\n  template: [%s]\n  want: [%s]\n  got:  [%s]\n",
                        spec_files[f], name, fr_status_name(st), rerr.message, tpl, want,
                        fr_strbuf_cstr(&out));
            }
            fr_strbuf_free(&out);
            fr_mval_destroy(data);
        }
        cJSON_Delete(doc);
    }
    fprintf(stderr, "mustache spec: %d of %d cases pass\n", total - failed, total);
    assert_int_equal(failed, 0);
    assert_int_equal(total, 136);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spec),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
