/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Mustache parser: source -> flat program of text runs and tags. Standalone tags (a section,
 * inverted, close, comment, partial or delimiter tag alone on its line) take their line's
 * whitespace and newline with them, as the spec requires.
 */
#include "mustache_parse.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"
#include "flatride/mustache.h"

enum { DELIM_MAX = 16 };

typedef struct parser {
    mu_template *tpl;
    const char *src;
    size_t src_len;
    char otag[DELIM_MAX + 1], ctag[DELIM_MAX + 1];
    size_t line_pos; /* lines counted up to here */
    int line;        /* line at line_pos */
    fr_error *err;
} parser;

static char *dup_n(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

void mu_template_free(mu_template *tpl)
{
    if (!tpl)
        return;
    for (size_t i = 0; i < tpl->n_nodes; i++) {
        free(tpl->nodes[i].name);
        free(tpl->nodes[i].indent);
    }
    free(tpl->nodes);
    free(tpl->name);
    free(tpl->src);
    *tpl = (mu_template){0};
}

static mu_node *push_node(parser *p, mu_kind kind, int line)
{
    mu_template *t = p->tpl;
    if (fr_grow((void **)&t->nodes, &t->cap_nodes, t->n_nodes + 1, sizeof *t->nodes, 32) !=
        FR_OK)
        return NULL;
    mu_node *n = &t->nodes[t->n_nodes++];
    *n = (mu_node){.kind = kind, .line = line};
    return n;
}

static fr_status nomem(parser *p)
{
    return fr_error_set(p->err, FR_ERR_NOMEM, "%s: out of memory", p->tpl->name);
}

static fr_status push_text(parser *p, size_t from, size_t to)
{
    if (to <= from)
        return FR_OK;
    mu_node *n = push_node(p, MU_TEXT, 0);
    if (!n)
        return nomem(p);
    n->text_off = from;
    n->text_len = to - from;
    return FR_OK;
}

/* Line number of position pos (positions only move forward). */
static int line_at(parser *p, size_t pos)
{
    for (; p->line_pos < pos; p->line_pos++)
        if (p->src[p->line_pos] == '\n')
            p->line++;
    return p->line;
}

static bool is_blank(char c)
{
    return c == ' ' || c == '\t';
}

static bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/* Find needle in src[from..], or SIZE_MAX. */
static size_t find(const parser *p, size_t from, const char *needle)
{
    size_t n = strlen(needle);
    if (n == 0 || from > p->src_len)
        return SIZE_MAX;
    const char *hit = strstr(p->src + from, needle);
    return hit ? (size_t)(hit - p->src) : SIZE_MAX;
}

/* New delimiters from the inside of {{=open close=}}. */
static fr_status set_delimiters(parser *p, const char *s, size_t n, int line)
{
    size_t i = 0;
    while (i < n && is_space(s[i]))
        i++;
    size_t a0 = i;
    while (i < n && !is_space(s[i]))
        i++;
    size_t a1 = i;
    while (i < n && is_space(s[i]))
        i++;
    size_t b0 = i;
    while (i < n && !is_space(s[i]))
        i++;
    size_t b1 = i;
    while (i < n && is_space(s[i]))
        i++;
    size_t la = a1 - a0, lb = b1 - b0;
    if (i != n || la == 0 || lb == 0 || la > DELIM_MAX || lb > DELIM_MAX ||
        memchr(s + a0, '=', la) || memchr(s + b0, '=', lb))
        return fr_error_set_at(p->err, FR_ERR_TEMPLATE, p->tpl->name, line,
                               "bad delimiter tag: expected {{=OPEN CLOSE=}} with two words "
                               "without '=' (at most %d bytes each)", DELIM_MAX);
    memcpy(p->otag, s + a0, la);
    p->otag[la] = '\0';
    memcpy(p->ctag, s + b0, lb);
    p->ctag[lb] = '\0';
    return FR_OK;
}

fr_status mu_parse(const char *name, const char *src, mu_template *tpl, fr_error *err)
{
    *tpl = (mu_template){0};
    tpl->name = dup_n(name ? name : "template", strlen(name ? name : "template"));
    tpl->src = dup_n(src, strlen(src));
    parser p = {.tpl = tpl, .src = tpl->src, .src_len = strlen(src), .line = 1, .err = err};
    strcpy(p.otag, "{{");
    strcpy(p.ctag, "}}");
    if (!tpl->name || !tpl->src) {
        mu_template_free(tpl);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }

    size_t open_idx[FR_MUSTACHE_MAX_NESTING];
    int depth = 0;
    size_t pos = 0, line_start = 0;
    bool line_has_tag = false;
    fr_status st = FR_OK;

    for (;;) {
        size_t t = find(&p, pos, p.otag);
        if (t == SIZE_MAX) {
            st = push_text(&p, pos, p.src_len);
            break;
        }
        for (size_t i = pos; i < t; i++) {
            if (p.src[i] == '\n') {
                line_start = i + 1;
                line_has_tag = false;
            }
        }
        int line = line_at(&p, t);
        size_t c = t + strlen(p.otag);
        char type = p.src[c];
        char close[DELIM_MAX + 2];
        if (type == '{' || type == '=') {
            close[0] = type == '{' ? '}' : '=';
            strcpy(close + 1, p.ctag);
        } else {
            strcpy(close, p.ctag);
        }
        if (strchr("{=#^/!>&", type) && type != '\0')
            c++;
        else
            type = 'v';
        size_t e = find(&p, c, close);
        if (e == SIZE_MAX) {
            st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, line,
                                 "unclosed tag: '%s' without a matching '%s'", p.otag, close);
            break;
        }
        size_t tag_end = e + strlen(close);
        /* Inner text, trimmed. */
        size_t n0 = c, n1 = e;
        while (n0 < n1 && is_space(p.src[n0]))
            n0++;
        while (n1 > n0 && is_space(p.src[n1 - 1]))
            n1--;

        bool standalone = false;
        size_t next = tag_end;
        if (strchr("#^/!>=", type) && !line_has_tag) {
            bool blank_before = true;
            for (size_t i = line_start; i < t; i++)
                if (!is_blank(p.src[i]))
                    blank_before = false;
            size_t r = tag_end;
            while (r < p.src_len && is_blank(p.src[r]))
                r++;
            bool blank_after = false;
            if (r == p.src_len) {
                blank_after = true;
            } else if (p.src[r] == '\n') {
                blank_after = true;
                r++;
            } else if (p.src[r] == '\r' && p.src[r + 1] == '\n') {
                blank_after = true;
                r += 2;
            }
            if (blank_before && blank_after) {
                standalone = true;
                next = r;
            }
        }
        st = push_text(&p, pos, standalone ? line_start : t);
        if (st != FR_OK)
            break;

        if (type != '!' && type != '=' && n1 == n0) {
            st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, line, "empty tag name");
            break;
        }
        mu_node *node = NULL;
        switch (type) {
        case '!':
            break;
        case '=':
            st = set_delimiters(&p, p.src + c, e - c, line);
            break;
        case '#':
        case '^':
            if (depth >= FR_MUSTACHE_MAX_NESTING) {
                st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, line,
                                     "sections nested deeper than %d", FR_MUSTACHE_MAX_NESTING);
                break;
            }
            node = push_node(&p, type == '#' ? MU_SECTION : MU_INVERTED, line);
            if (node)
                open_idx[depth++] = tpl->n_nodes - 1;
            break;
        case '/': {
            if (depth == 0) {
                st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, line,
                                     "close tag '%.*s' without an open section", (int)(n1 - n0),
                                     p.src + n0);
                break;
            }
            mu_node *open = &tpl->nodes[open_idx[depth - 1]];
            if (strlen(open->name) != n1 - n0 || memcmp(open->name, p.src + n0, n1 - n0) != 0) {
                st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, line,
                                     "mismatched close tag: '%.*s' closes section '%s' opened "
                                     "at line %d", (int)(n1 - n0), p.src + n0, open->name,
                                     open->line);
                break;
            }
            open->end = tpl->n_nodes;
            depth--;
            break;
        }
        case '>':
            node = push_node(&p, MU_PARTIAL, line);
            if (node && standalone && t > line_start) {
                node->indent = dup_n(p.src + line_start, t - line_start);
                if (!node->indent)
                    st = nomem(&p);
            }
            break;
        case '&':
        case '{':
            node = push_node(&p, MU_RAW, line);
            break;
        default:
            node = push_node(&p, MU_VAR, line);
            break;
        }
        if (st != FR_OK)
            break;
        if (strchr("#^>&{v", type)) {
            if (!node) {
                st = nomem(&p);
                break;
            }
            node->name = dup_n(p.src + n0, n1 - n0);
            if (!node->name) {
                st = nomem(&p);
                break;
            }
        }
        line_at(&p, tag_end);
        if (standalone) {
            line_start = next;
            line_has_tag = false;
        } else {
            for (size_t i = t; i < tag_end; i++)
                if (p.src[i] == '\n')
                    line_start = i + 1;
            line_has_tag = true;
        }
        pos = next;
    }
    if (st == FR_OK && depth > 0) {
        mu_node *open = &tpl->nodes[open_idx[depth - 1]];
        st = fr_error_set_at(err, FR_ERR_TEMPLATE, tpl->name, open->line,
                             "unclosed section '%s' (no {{/%s}} before the end)", open->name,
                             open->name);
    }
    if (st != FR_OK)
        mu_template_free(tpl);
    return st;
}
