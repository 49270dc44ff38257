/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parsed Mustache templates: a flat program shared by the parser and the renderer. */
#ifndef FLATRIDE_REPORT_MUSTACHE_PARSE_H
#define FLATRIDE_REPORT_MUSTACHE_PARSE_H

#include <stddef.h>

#include "flatride/status.h"

typedef enum mu_kind {
    MU_TEXT,     /* literal bytes of the source */
    MU_VAR,      /* {{name}}: escaped */
    MU_RAW,      /* {{{name}}} / {{& name}} */
    MU_SECTION,  /* {{#name}} ... {{/name}}: body is nodes (index, end) */
    MU_INVERTED, /* {{^name}} ... {{/name}} */
    MU_PARTIAL   /* {{> name}} with the indentation of a standalone tag */
} mu_kind;

typedef struct mu_node {
    mu_kind kind;
    int line;           /* 1-based line of the tag in the source */
    size_t text_off;    /* TEXT: offset into the source */
    size_t text_len;    /* TEXT: bytes */
    char *name;         /* tags: trimmed name (owned) */
    char *indent;       /* PARTIAL: whitespace before a standalone tag, or NULL (owned) */
    size_t end;         /* SECTION/INVERTED: index of the first node after the body */
} mu_node;

typedef struct mu_template {
    char *name;         /* for messages (owned) */
    char *src;          /* the source text (owned) */
    mu_node *nodes;
    size_t n_nodes, cap_nodes;
} mu_template;

/* Parse src (copied) into *tpl. On failure *tpl is freed and err says "name:line: problem". */
fr_status mu_parse(const char *name, const char *src, mu_template *tpl, fr_error *err);
void mu_template_free(mu_template *tpl);

#endif
