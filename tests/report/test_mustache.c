/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Template errors, escaping of hostile data, partial path escapes, the value tree. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/fileio.h"
#include "flatride/mustache.h"

static fr_status render(const char *tpl, const fr_mval *ctx, fr_strbuf *out, fr_error *err)
{
    fr_strbuf_reset(out);
    fr_error_clear(err);
    return fr_mustache_render("page.mustache", tpl, ctx, NULL, out, err);
}

static void expect_error(const char *tpl, const char *where, const char *what)
{
    fr_strbuf out = {0};
    fr_error err = {0};
    fr_mval *ctx = fr_mval_object();
    fr_status st = render(tpl, ctx, &out, &err);
    fr_mval_destroy(ctx);
    fr_strbuf_free(&out);
    if (st != FR_ERR_TEMPLATE || strncmp(err.message, where, strlen(where)) != 0 ||
        !strstr(err.message, what))
        fail_msg("template [%s]: got %s '%s', want '%s...%s'", tpl, fr_status_name(st),
                 err.message, where, what);
}

static void test_errors(void **state)
{
    (void)state;
    expect_error("a\nb\n{{#items}}\nx\n", "page.mustache:3: ", "unclosed section 'items'");
    expect_error("{{#a}}\n{{#b}}\n{{/a}}\n", "page.mustache:3: ", "mismatched close tag");
    expect_error("\n\n{{/a}}", "page.mustache:3: ", "without an open section");
    expect_error("x\n{{=<% %> extra=}}", "page.mustache:2: ", "bad delimiter");
    expect_error("{{=<%=}}", "page.mustache:1: ", "bad delimiter");
    expect_error("{{= =}}", "page.mustache:1: ", "bad delimiter");
    expect_error("line\n  {{name", "page.mustache:2: ", "unclosed tag");
    expect_error("{{{name}}", "page.mustache:1: ", "unclosed tag");
    expect_error("{{}}", "page.mustache:1: ", "empty tag");
    expect_error("{{!\n\n}}{{#a}}", "page.mustache:3: ", "unclosed section");
    /* A syntax check alone finds the same problems. */
    fr_error err = {0};
    assert_int_equal(fr_mustache_check("t", "{{#a}}", &err), FR_ERR_TEMPLATE);
    assert_string_equal(err.message, "t:1: unclosed section 'a' (no {{/a}} before the end)");
    fr_error_clear(&err);
    assert_int_equal(fr_mustache_check("t", "{{#a}}{{/a}}", &err), FR_OK);
}

static void test_hostile_data_is_escaped(void **state)
{
    (void)state;
    fr_mval *ctx = fr_mval_object();
    fr_mval_set_string(ctx, "name", "<script>alert('x')</script> & \"Jag\" {{name}} {{{x}}}");
    fr_mval_set_string(ctx, "x", "SHOULD-NOT-APPEAR");
    fr_mval *list = fr_mval_list();
    fr_mval_append(list, fr_mval_string("<b>"));
    fr_mval_set(ctx, "list", list);
    assert_false(fr_mval_failed(ctx));
    fr_strbuf out = {0};
    fr_error err = {0};
    assert_int_equal(render("<p title=\"{{name}}\">{{name}}</p>{{#list}}{{.}}{{/list}}", ctx, &out, &err), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&out),
                        "<p title=\"&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; "
                        "&quot;Jag&quot; {{name}} {{{x}}}\">&lt;script&gt;alert(&#39;x&#39;)&lt;"
                        "/script&gt; &amp; &quot;Jag&quot; {{name}} {{{x}}}</p>&lt;b&gt;");
    assert_null(strstr(fr_strbuf_cstr(&out), "SHOULD-NOT-APPEAR"));
    /* Raw output is raw, and only where the template asks for it. */
    assert_int_equal(render("{{{x}}}|{{& x}}", ctx, &out, &err), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&out), "SHOULD-NOT-APPEAR|SHOULD-NOT-APPEAR");
    fr_strbuf_free(&out);
    fr_mval_destroy(ctx);
}

static void test_values(void **state)
{
    (void)state;
    fr_mval *ctx = fr_mval_object();
    fr_mval_set_number(ctx, "a", 1.210);
    fr_mval_set_number(ctx, "b", 85);
    fr_mval_set_number(ctx, "c", -0.0);
    fr_mval_set_number(ctx, "d", 1e-7);
    fr_mval_set_bool(ctx, "t", true);
    fr_mval_set_string(ctx, "empty", "");
    fr_mval_set_stringf(ctx, "f", "%s-%d", "fig", 3);
    fr_mval_set_string(ctx, "a", "replaced");
    assert_int_equal(fr_mval_length(ctx), 7);
    fr_strbuf out = {0};
    fr_error err = {0};
    assert_int_equal(render("{{a}} {{b}} {{c}} {{d}} {{t}} [{{#empty}}x{{/empty}}{{^empty}}none{{/empty}}] {{f}}",
                            ctx, &out, &err), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&out), "replaced 85 0 1e-07 true [none] fig-3");
    fr_mval *copy = fr_mval_copy(ctx);
    assert_string_equal(fr_mval_str(fr_mval_get(copy, "f")), "fig-3");
    fr_mval_destroy(copy);
    /* Set/append take ownership even when they fail. */
    assert_int_equal(fr_mval_append(ctx, fr_mval_string("x")), FR_ERR_USAGE);
    assert_true(fr_mval_failed(ctx));
    assert_int_equal(fr_mval_set(ctx, "k", NULL), FR_ERR_NOMEM);
    fr_mval_destroy(ctx);
    fr_mval_destroy(NULL);
    fr_strbuf_free(&out);
}

static void test_limits(void **state)
{
    (void)state;
    fr_mval *ctx = fr_mval_object();
    fr_mval *l = fr_mval_list();
    for (int i = 0; i < 16; i++)
        fr_mval_append(l, fr_mval_number(i));
    fr_mval_set(ctx, "l", l);
    fr_strbuf out = {0};
    fr_error err = {0};
    /* 16^8 items of output would be 4 GiB: stopped by the output limit. */
    const char *tpl = "{{#l}}{{#l}}{{#l}}{{#l}}{{#l}}{{#l}}{{#l}}{{#l}}xxxxxxxxxxxxxxxx"
                      "{{/l}}{{/l}}{{/l}}{{/l}}{{/l}}{{/l}}{{/l}}{{/l}}";
    assert_int_equal(render(tpl, ctx, &out, &err), FR_ERR_LIMIT);
    /* Self-recursive partials are stopped too. */
    fr_strbuf_free(&out);
    fr_mval_destroy(ctx);
}

static char tmp_root[256];

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int setup_dir(void **state)
{
    (void)state;
    snprintf(tmp_root, sizeof tmp_root, "mustache_dir_XXXXXX");
    if (!mkdtemp(tmp_root))
        return -1;
    char p[512];
    snprintf(p, sizeof p, "%s/templates", tmp_root);
    mkdir(p, 0755);
    snprintf(p, sizeof p, "%s/templates/parts", tmp_root);
    mkdir(p, 0755);
    snprintf(p, sizeof p, "%s/templates/page.mustache", tmp_root);
    write_file(p, "<h1>{{title}}</h1>\n  {{> parts/item}}\n");
    snprintf(p, sizeof p, "%s/templates/parts/item.mustache", tmp_root);
    write_file(p, "<p>{{title}}</p>\n<p>2</p>\n");
    snprintf(p, sizeof p, "%s/secret.mustache", tmp_root);
    write_file(p, "SECRET\n");
    snprintf(p, sizeof p, "%s/templates/self.mustache", tmp_root);
    write_file(p, "{{>self}}");
    char target[512];
    snprintf(target, sizeof target, "../secret.mustache");
    snprintf(p, sizeof p, "%s/templates/link.mustache", tmp_root);
    if (symlink(target, p) != 0)
        return -1;
    return 0;
}

static int teardown_dir(void **state)
{
    (void)state;
    const char *files[] = {"templates/page.mustache", "templates/parts/item.mustache",
                           "templates/self.mustache", "templates/link.mustache",
                           "secret.mustache", "templates/parts", "templates", ""};
    char p[512];
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(p, sizeof p, "%s/%s", tmp_root, files[i]);
        remove(p);
    }
    return 0;
}

static void test_dir_loader(void **state)
{
    (void)state;
    char dir[512];
    snprintf(dir, sizeof dir, "%s/templates", tmp_root);
    fr_mval *ctx = fr_mval_object();
    fr_mval_set_string(ctx, "title", "A&B");
    fr_strbuf out = {0};
    fr_error err = {0};
    assert_int_equal(fr_mustache_render_dir(dir, "page", ctx, &out, &err), FR_OK);
    assert_string_equal(fr_strbuf_cstr(&out), "<h1>A&amp;B</h1>\n  <p>A&amp;B</p>\n  <p>2</p>\n");

    const char *bad[] = {"../secret", "/etc/passwd", "link", "parts/../../secret", "./page",
                         "parts//item", "", "a\\b", "page\n"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *text = NULL;
        fr_error_clear(&err);
        fr_status st = fr_mustache_dir_loader(dir, bad[i], &text, &err);
        if (st != FR_ERR_INPUT || !strstr(err.message, "leaves the templates directory"))
            fail_msg("name '%s': %s '%s'", bad[i], fr_status_name(st), err.message);
        assert_null(text);
    }
    /* The same through a template: the partial tag's location is named. */
    fr_strbuf_reset(&out);
    fr_error_clear(&err);
    fr_mustache_loader loader = {fr_mustache_dir_loader, dir};
    assert_int_equal(fr_mustache_render("t.mustache", "x\n{{> ../secret}}", ctx, &loader, &out, &err),
                     FR_ERR_INPUT);
    assert_non_null(strstr(err.message, "t.mustache:2: partial '../secret' leaves"));
    assert_null(strstr(fr_strbuf_cstr(&out), "SECRET"));
    fr_strbuf_reset(&out);
    fr_error_clear(&err);
    assert_int_equal(fr_mustache_render("t.mustache", "{{> link}}", ctx, &loader, &out, &err),
                     FR_ERR_INPUT);
    /* Missing: nothing with the spec's loader rules, an error for project templates. */
    char *text = NULL;
    assert_int_equal(fr_mustache_dir_loader(dir, "nothere", &text, &err), FR_ERR_NOT_FOUND);
    fr_strbuf_reset(&out);
    fr_error_clear(&err);
    assert_int_equal(fr_mustache_render_dir(dir, "nothere", ctx, &out, &err), FR_ERR_INPUT);
    /* Recursion without end is a limit error, not a crash. */
    fr_strbuf_reset(&out);
    fr_error_clear(&err);
    assert_int_equal(fr_mustache_render_dir(dir, "self", ctx, &out, &err), FR_ERR_LIMIT);
    assert_non_null(strstr(err.message, "partials nested deeper"));
    fr_strbuf_free(&out);
    fr_mval_destroy(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_hostile_data_is_escaped),
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_limits),
        cmocka_unit_test_setup_teardown(test_dir_loader, setup_dir, teardown_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
