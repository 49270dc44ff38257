/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/strbuf.h - a growable NUL-terminated byte string (for JSON, CSV, HTML, messages).
 *
 * A zero-initialised fr_strbuf is empty and valid. Appends that fail to allocate set the
 * sticky `failed` flag and leave the content as it was; check it once at the end.
 * The buffer owns `data`; fr_strbuf_free() releases it (safe on an empty buffer).
 */
#ifndef FLATRIDE_STRBUF_H
#define FLATRIDE_STRBUF_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/status.h"

typedef struct fr_strbuf {
    char *data;       /* NUL-terminated when len > 0 or after any append; may be NULL if empty */
    size_t len;       /* bytes used, excluding the NUL */
    size_t cap;       /* bytes allocated */
    bool failed;      /* an allocation failed (sticky) */
} fr_strbuf;

void fr_strbuf_free(fr_strbuf *sb);
void fr_strbuf_reset(fr_strbuf *sb);                 /* len = 0, keeps the allocation */
bool fr_strbuf_reserve(fr_strbuf *sb, size_t extra_bytes);
void fr_strbuf_append(fr_strbuf *sb, const char *s);
void fr_strbuf_append_n(fr_strbuf *sb, const char *s, size_t n_bytes);
void fr_strbuf_append_char(fr_strbuf *sb, char c);
void fr_strbuf_appendf(fr_strbuf *sb, const char *fmt, ...) FR_PRINTF(2, 3);
/* s as a JSON string literal: quotes, backslash, control characters and DEL escaped. */
void fr_strbuf_append_json_string(fr_strbuf *sb, const char *s);
/* s (NULL: "") as HTML text or an attribute value in either quotes: & < > " ' escaped. The
 * one HTML escaper (the templates' {{var}}, the report's paragraphs, the check's page). */
void fr_strbuf_append_html(fr_strbuf *sb, const char *s);
/* The first n_bytes of s, escaped as fr_strbuf_append_html. */
void fr_strbuf_append_html_n(fr_strbuf *sb, const char *s, size_t n_bytes);
/* s (NULL: "") as XML 1.0 text or an attribute value in either quotes (JUnit files): & < > " '
 * escaped, a line end as &#10; so that an attribute keeps it, the other control characters but
 * tab dropped (XML 1.0 has none). */
void fr_strbuf_append_xml(fr_strbuf *sb, const char *s);
/* Content as a C string ("" when empty); valid until the next append or free. */
const char *fr_strbuf_cstr(const fr_strbuf *sb);
/* Hand the allocation to the caller (caller frees); the buffer becomes empty. */
char *fr_strbuf_take(fr_strbuf *sb);

/* A malloc'ed copy of s (NULL s is copied as ""), or NULL when out of memory; the caller
 * frees it. The one string duplicator of the project (C11 has no strdup). */
char *fr_str_dup(const char *s);

#endif
