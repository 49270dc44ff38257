/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/utf8.h - the one strict UTF-8 check, for every text that comes from a user: vehicle
 * files, --set values, batch lines.
 *
 * Strict means: no overlong forms, no surrogates (U+D800..U+DFFF), nothing above U+10FFFF, no
 * truncated sequence or stray continuation byte. Text values also may not hold control
 * characters (C0 except tab, DEL, C1 U+0080..U+009F): an ESC would reach terminals, a newline
 * would break the INI file flatride writes back.
 */
#ifndef FLATRIDE_UTF8_H
#define FLATRIDE_UTF8_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Decode one UTF-8 scalar value from s (n bytes available). Returns the number of bytes used
 * (1..4) and stores the value, or 0 for an invalid sequence (overlong, surrogate, > U+10FFFF,
 * truncated, stray continuation byte). */
size_t fr_utf8_decode(const char *s, size_t n, uint32_t *codepoint);

/* Why a character may not appear in text. */
typedef enum fr_text_fault {
    FR_TEXT_OK = 0,
    FR_TEXT_INVALID_UTF8, /* not a valid sequence (see fr_utf8_decode) */
    FR_TEXT_CONTROL       /* a valid control character other than tab */
} fr_text_fault;

/* Length (1..4) of the character at s (n > 0 bytes available) when it may appear in text;
 * 0 otherwise, with *fault saying why and *codepoint the value when it is valid UTF-8. */
size_t fr_text_char(const char *s, size_t n, uint32_t *codepoint, fr_text_fault *fault);

/* The first offending character of s[0..n): returns its byte offset (n when all is well) and
 * fills *fault and *codepoint as fr_text_char does. */
size_t fr_text_find_fault(const char *s, size_t n, uint32_t *codepoint, fr_text_fault *fault);

/* The same for a text file: line ends ('\n', '\r') are allowed, and *line (1-based) says
 * on which line the offending character is. */
size_t fr_text_find_fault_in_lines(const char *s, size_t n, int *line, uint32_t *codepoint,
                                   fr_text_fault *fault);

/* Describe the fault at s[at] in buf: "invalid UTF-8 (byte 0xe9)" or "control character
 * U+001B". Returns buf. */
const char *fr_text_fault_describe(const char *s, size_t at, fr_text_fault fault,
                                   uint32_t codepoint, char *buf, size_t buf_size);

/* fr_text_find_fault and fr_text_fault_describe in one: true when s[0..n) has a fault, with
 * its offset in *at and its description in what. */
bool fr_text_first_fault(const char *s, size_t n, size_t *at, char *what, size_t what_size);

#endif
