/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A short form may drop words, never the unit of a number it keeps: "α = 1.24" for
 * "α = 1.24 m" would show a reader a length without its unit. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "chart_internal.h"

static bool is_num_char(char c)
{
    return isdigit((unsigned char)c) || c == '.';
}

/* A number starts after neither a digit, a point nor a letter ("J2" is a name). */
static bool starts_number(const char *s, const char *p)
{
    return p == s || !(is_num_char(p[-1]) || isalpha((unsigned char)p[-1]));
}

/* The number starting at s (digits with at most one point), its length; 0 when none. */
static size_t number_len(const char *s)
{
    size_t n = 0;
    bool point = false;
    while (isdigit((unsigned char)s[n]) || (s[n] == '.' && !point && isdigit((unsigned char)s[n + 1]))) {
        point |= s[n] == '.';
        n++;
    }
    return n;
}

/* Words a label puts after a number that are not its unit ("0.805 at the design speed"). */
static bool is_word(const char *u)
{
    static const char *const words[] = {"at", "and", "or", "to", "of", "on", "for", "from",
                                        "with", "the", "ahead", "behind", "above", "below",
                                        "is", "as", "than", "times", "x"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strcmp(u, words[i]) == 0)
            return true;
    return false;
}

/* The unit after a number ending at s: one optional space, then a run up to a space or
 * punctuation that closes a phrase. A run that starts with ASCII punctuation or a digit is
 * no unit ("1.24 (H", "0.53, ..."). Writes the unit to u; false when there is none. */
static bool unit_after(const char *s, char *u, size_t cap)
{
    if (*s == ' ')
        s++;
    unsigned char c0 = (unsigned char)*s;
    if (!c0 || isdigit(c0) || (c0 < 0x80 && ispunct(c0) && c0 != '%'))
        return false;
    size_t n = 0;
    while (s[n] && s[n] != ' ' && !strchr("),;:", s[n]))
        n++;
    if (n == 0 || n >= cap)
        return false;
    memcpy(u, s, n);
    u[n] = '\0';
    return !is_word(u);
}

/* The first occurrence of the number num (length n) as a whole number in s, or NULL. */
static const char *find_number(const char *s, const char *num, size_t n)
{
    for (const char *p = s; (p = strstr(p, num)) != NULL; p++) {
        bool start = starts_number(s, p);
        if (start && !is_num_char(p[n]))
            return p;
    }
    return NULL;
}

bool chart_short_keeps_units(const char *full, const char *brief, char *why, size_t cap)
{
    if (!full || !brief)
        return true;
    for (const char *p = brief; *p;) {
        size_t n = starts_number(brief, p) ? number_len(p) : 0;
        if (n == 0) {
            p++;
            continue;
        }
        char num[48], uf[32], ub[32];
        if (n < sizeof num) {
            memcpy(num, p, n);
            num[n] = '\0';
            const char *f = find_number(full, num, n);
            if (f && unit_after(f + n, uf, sizeof uf) &&
                !(unit_after(p + n, ub, sizeof ub) && strcmp(uf, ub) == 0)) {
                snprintf(why, cap, "short form '%s' drops the unit '%s' of %s in '%s'", brief, uf,
                         num, full);
                return false;
            }
        }
        p += n;
    }
    return true;
}
