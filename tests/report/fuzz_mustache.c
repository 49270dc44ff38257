/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target for the Mustache engine: the input is a template, rendered with a small
 * fixed context and two partials (one of them the input itself, to reach recursion limits).
 * Build with -DFLATRIDE_FUZZ=ON -DCMAKE_C_COMPILER=clang; run
 *   fuzz_mustache tests/report/corpus/mustache -max_total_time=60
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/mustache.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct fuzz_partials {
    const char *self;
} fuzz_partials;

static fr_status fuzz_loader(void *user, const char *name, char **text_out, fr_error *err)
{
    (void)err;
    const fuzz_partials *p = user;
    const char *text = NULL;
    if (strcmp(name, "self") == 0)
        text = p->self;
    else if (strcmp(name, "item") == 0)
        text = "<li>{{name}}: {{value}}</li>\n";
    if (!text)
        return FR_ERR_NOT_FOUND;
    *text_out = strdup(text);
    return *text_out ? FR_OK : FR_ERR_NOMEM;
}

static fr_mval *make_context(void)
{
    fr_mval *root = fr_mval_object();
    fr_mval_set_string(root, "name", "<Jaguar & \"Co\">");
    fr_mval_set_number(root, "value", 1.21);
    fr_mval_set_bool(root, "yes", true);
    fr_mval_set_bool(root, "no", false);
    fr_mval_set(root, "nothing", fr_mval_null());
    fr_mval *list = fr_mval_list();
    for (int i = 0; i < 3; i++) {
        fr_mval *o = fr_mval_object();
        fr_mval_set_number(o, "value", i);
        fr_mval_set_string(o, "name", i == 1 ? "{{name}}" : "item");
        fr_mval_append(list, o);
    }
    fr_mval_set(root, "items", list);
    fr_mval *nested = fr_mval_object();
    fr_mval_set(nested, "inner", fr_mval_copy(root));
    fr_mval_set(root, "nested", nested);
    return root;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1 << 16)
        return 0;
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    fr_mval *ctx = make_context();
    fuzz_partials parts = {text};
    fr_mustache_loader loader = {fuzz_loader, &parts};
    fr_strbuf out = {0};
    fr_error err = {0};
    fr_mustache_render("fuzz", text, ctx, &loader, &out, &err);
    fr_mustache_check("fuzz", text, &err);
    fr_strbuf_free(&out);
    fr_mval_destroy(ctx);
    free(text);
    return 0;
}
