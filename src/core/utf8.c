/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/utf8.h"

#include <stdio.h>

size_t fr_utf8_decode(const char *str, size_t n, uint32_t *codepoint)
{
    const unsigned char *s = (const unsigned char *)str;
    if (n == 0)
        return 0;
    unsigned c = s[0];
    size_t len;
    uint32_t v, min;
    if (c < 0x80) {
        *codepoint = c;
        return 1;
    } else if ((c & 0xE0) == 0xC0) {
        len = 2, v = c & 0x1F, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
        len = 3, v = c & 0x0F, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
        len = 4, v = c & 0x07, min = 0x10000;
    } else {
        return 0; /* continuation byte or 0xF8..0xFF as a lead byte */
    }
    if (n < len)
        return 0;
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        v = (v << 6) | (s[i] & 0x3F);
    }
    if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))
        return 0;
    *codepoint = v;
    return len;
}

size_t fr_text_char(const char *s, size_t n, uint32_t *codepoint, fr_text_fault *fault)
{
    uint32_t cp = 0;
    size_t len = fr_utf8_decode(s, n, &cp);
    *codepoint = cp;
    if (len == 0) {
        *fault = FR_TEXT_INVALID_UTF8;
        return 0;
    }
    if ((cp < 0x20 && cp != '\t') || (cp >= 0x7f && cp <= 0x9f)) {
        *fault = FR_TEXT_CONTROL;
        return 0;
    }
    *fault = FR_TEXT_OK;
    return len;
}

size_t fr_text_find_fault(const char *s, size_t n, uint32_t *codepoint, fr_text_fault *fault)
{
    *fault = FR_TEXT_OK;
    *codepoint = 0;
    for (size_t at = 0; at < n;) {
        size_t len = fr_text_char(s + at, n - at, codepoint, fault);
        if (len == 0)
            return at;
        at += len;
    }
    return n;
}

size_t fr_text_find_fault_in_lines(const char *s, size_t n, int *line, uint32_t *codepoint,
                                   fr_text_fault *fault)
{
    *fault = FR_TEXT_OK;
    *codepoint = 0;
    *line = 1;
    for (size_t at = 0; at < n;) {
        if (s[at] == '\n' || s[at] == '\r') {
            *line += s[at] == '\n';
            at++;
            continue;
        }
        size_t len = fr_text_char(s + at, n - at, codepoint, fault);
        if (len == 0)
            return at;
        at += len;
    }
    return n;
}

const char *fr_text_fault_describe(const char *s, size_t at, fr_text_fault fault,
                                   uint32_t codepoint, char *buf, size_t buf_size)
{
    if (fault == FR_TEXT_CONTROL)
        snprintf(buf, buf_size, "control character U+%04X", (unsigned)codepoint);
    else if (fault == FR_TEXT_INVALID_UTF8)
        snprintf(buf, buf_size, "invalid UTF-8 (byte 0x%02x)", (unsigned)(unsigned char)s[at]);
    else
        snprintf(buf, buf_size, "valid text");
    return buf;
}

bool fr_text_first_fault(const char *s, size_t n, size_t *at, char *what, size_t what_size)
{
    uint32_t cp;
    fr_text_fault fault;
    *at = fr_text_find_fault(s, n, &cp, &fault);
    if (*at >= n)
        return false;
    fr_text_fault_describe(s, *at, fault, cp, what, what_size);
    return true;
}
