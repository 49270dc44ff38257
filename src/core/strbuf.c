/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/strbuf.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"

void fr_strbuf_free(fr_strbuf *sb)
{
    free(sb->data);
    *sb = (fr_strbuf){0};
}

void fr_strbuf_reset(fr_strbuf *sb)
{
    sb->len = 0;
    if (sb->data)
        sb->data[0] = '\0';
}

bool fr_strbuf_reserve(fr_strbuf *sb, size_t extra)
{
    if (sb->failed)
        return false;
    if (extra > SIZE_MAX - sb->len - 1) {
        sb->failed = true;
        return false;
    }
    if (fr_grow((void **)&sb->data, &sb->cap, sb->len + extra + 1, 1, 64) != FR_OK) {
        sb->failed = true;
        return false;
    }
    return true;
}

void fr_strbuf_append_n(fr_strbuf *sb, const char *s, size_t n)
{
    if (!fr_strbuf_reserve(sb, n))
        return;
    memcpy(sb->data + sb->len, s, n);
    sb->len += n;
    sb->data[sb->len] = '\0';
}

void fr_strbuf_append(fr_strbuf *sb, const char *s)
{
    fr_strbuf_append_n(sb, s, strlen(s));
}

void fr_strbuf_append_char(fr_strbuf *sb, char c)
{
    fr_strbuf_append_n(sb, &c, 1);
}

void fr_strbuf_appendf(fr_strbuf *sb, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
        va_end(ap2);
        sb->failed = true;
        return;
    }
    if (fr_strbuf_reserve(sb, (size_t)n)) {
        vsnprintf(sb->data + sb->len, (size_t)n + 1, fmt, ap2);
        sb->len += (size_t)n;
    }
    va_end(ap2);
}

void fr_strbuf_append_json_string(fr_strbuf *sb, const char *s)
{
    fr_strbuf_append_char(sb, '"');
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fr_strbuf_append(sb, "\\\""); break;
        case '\\': fr_strbuf_append(sb, "\\\\"); break;
        case '\n': fr_strbuf_append(sb, "\\n"); break;
        case '\r': fr_strbuf_append(sb, "\\r"); break;
        case '\t': fr_strbuf_append(sb, "\\t"); break;
        default:
            if (*p < 0x20 || *p == 0x7f)
                fr_strbuf_appendf(sb, "\\u%04x", *p);
            else
                fr_strbuf_append_char(sb, (char)*p);
        }
    }
    fr_strbuf_append_char(sb, '"');
}

void fr_strbuf_append_html_n(fr_strbuf *sb, const char *s, size_t n_bytes)
{
    const char *run = s, *end = s + n_bytes;
    for (const char *p = s; p < end; p++) {
        const char *rep = NULL;
        switch (*p) {
        case '&': rep = "&amp;"; break;
        case '<': rep = "&lt;"; break;
        case '>': rep = "&gt;"; break;
        case '"': rep = "&quot;"; break;
        case '\'': rep = "&#39;"; break;
        default: break;
        }
        if (rep) {
            fr_strbuf_append_n(sb, run, (size_t)(p - run));
            fr_strbuf_append(sb, rep);
            run = p + 1;
        }
    }
    fr_strbuf_append_n(sb, run, (size_t)(end - run));
}

void fr_strbuf_append_html(fr_strbuf *sb, const char *s)
{
    s = s ? s : "";
    fr_strbuf_append_html_n(sb, s, strlen(s));
}

void fr_strbuf_append_xml(fr_strbuf *sb, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
        switch (*p) {
        case '&': fr_strbuf_append(sb, "&amp;"); break;
        case '<': fr_strbuf_append(sb, "&lt;"); break;
        case '>': fr_strbuf_append(sb, "&gt;"); break;
        case '"': fr_strbuf_append(sb, "&quot;"); break;
        case '\'': fr_strbuf_append(sb, "&apos;"); break;
        case '\n': fr_strbuf_append(sb, "&#10;"); break; /* an attribute keeps its line ends */
        default:
            if (*p >= 0x20 || *p == '\t')
                fr_strbuf_append_char(sb, (char)*p);
            /* other control characters are not XML 1.0: dropped */
        }
    }
}

const char *fr_strbuf_cstr(const fr_strbuf *sb)
{
    return sb->data ? sb->data : "";
}

char *fr_strbuf_take(fr_strbuf *sb)
{
    char *p = sb->data;
    if (!p) {
        p = malloc(1);
        if (p)
            p[0] = '\0';
    }
    *sb = (fr_strbuf){0};
    return p;
}

char *fr_str_dup(const char *s)
{
    const char *src = s ? s : "";
    size_t n = strlen(src) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, src, n);
    return d;
}
