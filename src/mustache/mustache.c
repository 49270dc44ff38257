/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mustache renderer: walks a parsed program over a context stack of fr_mval values. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"
#include "flatride/mustache.h"
#include "flatride/numfmt.h"
#include "mustache_parse.h"

/* A parsed partial, keyed by name and indentation (indentation is applied to the source). */
typedef struct partial_entry {
    char *name;
    char *indent;
    bool missing;
    mu_template tpl;
    struct partial_entry *next;
} partial_entry;

typedef struct renderer {
    const fr_mustache_loader *loader;
    fr_strbuf *out;
    size_t out_start;
    const fr_mval **stack;
    size_t n_stack, cap_stack;
    partial_entry *partials;
    int partial_depth;
    fr_error *err;
} renderer;

enum { RENDER_MAX_STACK = FR_MUSTACHE_MAX_DEPTH * 16 };

static fr_status nomem(renderer *r)
{
    return fr_error_set(r->err, FR_ERR_NOMEM, "template: out of memory");
}

static fr_status check_out(renderer *r, const mu_template *t, int line)
{
    if (r->out->failed)
        return nomem(r);
    if (r->out->len - r->out_start > FR_MUSTACHE_MAX_OUTPUT)
        return fr_error_set_at(r->err, FR_ERR_LIMIT, t->name, line,
                               "output exceeds %d bytes", FR_MUSTACHE_MAX_OUTPUT);
    return FR_OK;
}

static fr_status push_ctx(renderer *r, const fr_mval *v, const mu_template *t, int line)
{
    if (r->n_stack >= RENDER_MAX_STACK)
        return fr_error_set_at(r->err, FR_ERR_LIMIT, t->name, line,
                               "context nested deeper than %d", RENDER_MAX_STACK);
    if (fr_grow((void **)&r->stack, &r->cap_stack, r->n_stack + 1, sizeof *r->stack, 16) !=
        FR_OK)
        return nomem(r);
    r->stack[r->n_stack++] = v;
    return FR_OK;
}

/* The value a (possibly dotted) name refers to, or NULL. */
static const fr_mval *lookup(const renderer *r, const char *name)
{
    if (strcmp(name, ".") == 0)
        return r->n_stack ? r->stack[r->n_stack - 1] : NULL;
    const char *dot = strchr(name, '.');
    size_t head_len = dot ? (size_t)(dot - name) : strlen(name);
    char head[256];
    if (head_len >= sizeof head)
        return NULL;
    memcpy(head, name, head_len);
    head[head_len] = '\0';
    const fr_mval *v = NULL;
    for (size_t i = r->n_stack; i-- > 0;) {
        v = fr_mval_get(r->stack[i], head);
        if (v)
            break;
    }
    while (v && dot) {
        const char *part = dot + 1;
        dot = strchr(part, '.');
        size_t n = dot ? (size_t)(dot - part) : strlen(part);
        if (n >= sizeof head)
            return NULL;
        memcpy(head, part, n);
        head[n] = '\0';
        v = fr_mval_get(v, head);
    }
    return v;
}

static bool truthy(const fr_mval *v)
{
    switch (fr_mval_kind_of(v)) {
    case FR_MVAL_NULL:
        return false;
    case FR_MVAL_BOOL:
        return fr_mval_num(v) != 0;
    case FR_MVAL_STRING:
        return fr_mval_str(v)[0] != '\0';
    case FR_MVAL_LIST:
        return fr_mval_length(v) > 0;
    default:
        return true;
    }
}

static void append_value(fr_strbuf *out, const fr_mval *v, bool escape)
{
    char num[64];
    const char *s = NULL;
    switch (fr_mval_kind_of(v)) {
    case FR_MVAL_BOOL:
        s = fr_mval_num(v) != 0 ? "true" : "false";
        break;
    case FR_MVAL_NUMBER: {
        /* Whole numbers as integers ("10", not the shortest "1e+01"); others shortest. */
        double d = fr_mval_num(v);
        if (d == floor(d) && fabs(d) < 1e15)
            snprintf(num, sizeof num, "%.0f", d == 0 ? 0.0 : d);
        else
            fr_fmt_roundtrip(d, num, sizeof num);
        s = num;
        break;
    }
    case FR_MVAL_STRING:
        s = fr_mval_str(v);
        break;
    default:
        return;
    }
    if (escape)
        fr_strbuf_append_html(out, s);
    else
        fr_strbuf_append(out, s);
}

static fr_status render_range(renderer *r, const mu_template *t, size_t from, size_t to);

/* The partial's source with indent put before every line that has content. */
static char *indent_source(const char *src, const char *indent)
{
    size_t n_lines = 1, len = strlen(src), ilen = strlen(indent);
    for (const char *p = src; *p; p++)
        n_lines += *p == '\n';
    if (n_lines > (SIZE_MAX - len - 1) / (ilen + 1))
        return NULL;
    char *d = malloc(len + n_lines * ilen + 1);
    if (!d)
        return NULL;
    char *w = d;
    bool at_line_start = true;
    for (const char *p = src; *p; p++) {
        if (at_line_start) {
            memcpy(w, indent, ilen);
            w += ilen;
        }
        *w++ = *p;
        at_line_start = *p == '\n';
    }
    *w = '\0';
    return d;
}

static fr_status get_partial(renderer *r, const mu_node *node, partial_entry **out)
{
    const char *indent = node->indent ? node->indent : "";
    for (partial_entry *e = r->partials; e; e = e->next) {
        if (strcmp(e->name, node->name) == 0 && strcmp(e->indent, indent) == 0) {
            *out = e;
            return FR_OK;
        }
    }
    partial_entry *e = calloc(1, sizeof *e);
    if (!e)
        return nomem(r);
    e->name = malloc(strlen(node->name) + 1);
    e->indent = malloc(strlen(indent) + 1);
    if (!e->name || !e->indent) {
        free(e->name);
        free(e->indent);
        free(e);
        return nomem(r);
    }
    strcpy(e->name, node->name);
    strcpy(e->indent, indent);
    e->next = r->partials;
    r->partials = e;
    *out = e;

    char *text = NULL;
    fr_status st = FR_ERR_NOT_FOUND;
    if (r->loader && r->loader->load) {
        fr_error lerr = {0};
        st = r->loader->load(r->loader->user, node->name, &text, &lerr);
        if (st != FR_OK && st != FR_ERR_NOT_FOUND) {
            free(text);
            return fr_error_set(r->err, st, "%s", lerr.message);
        }
    }
    if (st == FR_ERR_NOT_FOUND || !text) {
        free(text);
        e->missing = true;
        return FR_OK;
    }
    if (indent[0]) {
        char *ind = indent_source(text, indent);
        free(text);
        if (!ind)
            return nomem(r);
        text = ind;
    }
    st = mu_parse(node->name, text, &e->tpl, r->err);
    free(text);
    return st;
}

static fr_status render_section(renderer *r, const mu_template *t, size_t i)
{
    const mu_node *node = &t->nodes[i];
    const fr_mval *v = lookup(r, node->name);
    bool yes = truthy(v);
    if (node->kind == MU_INVERTED)
        return yes ? FR_OK : render_range(r, t, i + 1, node->end);
    if (!yes)
        return FR_OK;
    if (fr_mval_kind_of(v) == FR_MVAL_LIST) {
        for (size_t k = 0, n = fr_mval_length(v); k < n; k++) {
            fr_status st = push_ctx(r, fr_mval_item(v, k), t, node->line);
            if (st == FR_OK)
                st = render_range(r, t, i + 1, node->end);
            r->n_stack--;
            if (st != FR_OK)
                return st;
        }
        return FR_OK;
    }
    fr_status st = push_ctx(r, v, t, node->line);
    if (st != FR_OK)
        return st;
    st = render_range(r, t, i + 1, node->end);
    r->n_stack--;
    return st;
}

static fr_status render_partial(renderer *r, const mu_template *t, const mu_node *node)
{
    if (r->partial_depth >= FR_MUSTACHE_MAX_DEPTH)
        return fr_error_set_at(r->err, FR_ERR_LIMIT, t->name, node->line,
                               "partials nested deeper than %d (recursive partial '%s'?)",
                               FR_MUSTACHE_MAX_DEPTH, node->name);
    partial_entry *e = NULL;
    fr_status st = get_partial(r, node, &e);
    if (st != FR_OK) {
        fr_error_prefix(r->err, "%s:%d", t->name, node->line);
        return st;
    }
    if (e->missing || e->tpl.n_nodes == 0)
        return FR_OK;
    r->partial_depth++;
    st = render_range(r, &e->tpl, 0, e->tpl.n_nodes);
    r->partial_depth--;
    return st;
}

static fr_status render_range(renderer *r, const mu_template *t, size_t from, size_t to)
{
    for (size_t i = from; i < to; i++) {
        const mu_node *node = &t->nodes[i];
        fr_status st = FR_OK;
        switch (node->kind) {
        case MU_TEXT:
            fr_strbuf_append_n(r->out, t->src + node->text_off, node->text_len);
            break;
        case MU_VAR:
        case MU_RAW:
            append_value(r->out, lookup(r, node->name), node->kind == MU_VAR);
            break;
        case MU_SECTION:
        case MU_INVERTED:
            st = render_section(r, t, i);
            i = node->end - 1;
            break;
        case MU_PARTIAL:
            st = render_partial(r, t, node);
            break;
        }
        if (st == FR_OK)
            st = check_out(r, t, node->line);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

fr_status fr_mustache_render(const char *template_name, const char *template_text,
                             const fr_mval *context, const fr_mustache_loader *loader,
                             fr_strbuf *out, fr_error *err)
{
    if (!template_text || !out)
        return fr_error_set(err, FR_ERR_USAGE, "fr_mustache_render: NULL template or output");
    mu_template tpl;
    fr_status st = mu_parse(template_name, template_text, &tpl, err);
    if (st != FR_OK)
        return st;
    renderer r = {.loader = loader, .out = out, .out_start = out->len, .err = err};
    fr_strbuf_append(out, ""); /* a valid C string even for empty output */
    st = push_ctx(&r, context, &tpl, 0);
    if (st == FR_OK)
        st = render_range(&r, &tpl, 0, tpl.n_nodes);
    if (st == FR_OK && out->failed)
        st = nomem(&r);
    for (partial_entry *e = r.partials; e;) {
        partial_entry *next = e->next;
        mu_template_free(&e->tpl);
        free(e->name);
        free(e->indent);
        free(e);
        e = next;
    }
    free(r.stack);
    mu_template_free(&tpl);
    return st;
}

fr_status fr_mustache_check(const char *template_name, const char *template_text, fr_error *err)
{
    if (!template_text)
        return fr_error_set(err, FR_ERR_USAGE, "fr_mustache_check: NULL template");
    mu_template tpl;
    fr_status st = mu_parse(template_name, template_text, &tpl, err);
    if (st == FR_OK)
        mu_template_free(&tpl);
    return st;
}
