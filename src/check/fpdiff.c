/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Which part of the renderer fingerprint differs, in words a person reads: the fingerprint is
 * "; "-separated components ("OSMesa llvmpipe (LLVM 15.0.6)", "OpenGL 4.5 (Core Profile) Mesa
 * 22.3.6", "x86_64", "FreeType ...", "fonts ...", "probe <hex>"), and within a component the
 * words that differ are named after the word before them ("Mesa 22.3.6 vs 23.2.1"), so a log
 * line names the change instead of showing two 400-character fingerprints.
 */
#include <stdio.h>
#include <string.h>

#include "check_private.h"

enum { MAX_PARTS = 16, MAX_WORDS = 24, PART_MAX = 512, WORD_SHOWN = 16 };

/* Split s at sep into at most max pieces (copied into buf, cap bytes each). */
static int split(const char *s, const char *sep, char (*buf)[PART_MAX], int max)
{
    int n = 0;
    size_t seplen = strlen(sep);
    while (s && *s && n < max) {
        const char *end = strstr(s, sep);
        size_t len = end ? (size_t)(end - s) : strlen(s);
        snprintf(buf[n++], PART_MAX, "%.*s", (int)len, s);
        s = end ? end + seplen : NULL;
    }
    return n;
}

/* A word as shown: brackets stripped, long hashes cut. */
static void shown(char *dst, size_t cap, const char *w)
{
    while (*w == '(')
        w++;
    size_t len = strlen(w);
    while (len && (w[len - 1] == ')' || w[len - 1] == ','))
        len--;
    if (len > WORD_SHOWN)
        snprintf(dst, cap, "%.*s...", WORD_SHOWN, w);
    else
        snprintf(dst, cap, "%.*s", (int)len, w);
}

static void append(char *out, size_t cap, const char *text)
{
    size_t n = strlen(out);
    snprintf(out + n, cap - n, "%s%s", n ? "; " : "", text);
}

/* The differing words of one component pair. */
static void diff_part(const char *a, const char *b, char *out, size_t cap)
{
    char wa[MAX_WORDS][PART_MAX], wb[MAX_WORDS][PART_MAX];
    int na = split(a, " ", wa, MAX_WORDS), nb = split(b, " ", wb, MAX_WORDS);
    if (na != nb) { /* another shape: the components whole */
        char sa[64], sb[64], line[160];
        snprintf(sa, sizeof sa, "%.60s", a);
        snprintf(sb, sizeof sb, "%.60s", b);
        snprintf(line, sizeof line, "%s vs %s", sa, sb);
        append(out, cap, line);
        return;
    }
    for (int i = 0; i < na; i++) {
        if (strcmp(wa[i], wb[i]) == 0)
            continue;
        char sa[64], sb[64], prev[64] = "", line[256];
        shown(sa, sizeof sa, wa[i]);
        shown(sb, sizeof sb, wb[i]);
        if (i > 0)
            shown(prev, sizeof prev, wa[i - 1]);
        snprintf(line, sizeof line, "%s%s%s vs %s", prev, prev[0] ? " " : "", sa, sb);
        append(out, cap, line);
    }
}

void fr_check_fingerprint_diff(const char *recorded, const char *current, char *out, size_t cap)
{
    char pa[MAX_PARTS][PART_MAX], pb[MAX_PARTS][PART_MAX];
    out[0] = '\0';
    if (!recorded || !recorded[0]) {
        snprintf(out, cap, "the manifest records no renderer");
        return;
    }
    int na = split(recorded, "; ", pa, MAX_PARTS), nb = split(current, "; ", pb, MAX_PARTS);
    int n = na > nb ? na : nb;
    for (int i = 0; i < n; i++) {
        if (i >= na || i >= nb) {
            char line[PART_MAX + 32];
            snprintf(line, sizeof line, "%s %.60s", i >= na ? "added" : "removed",
                     i >= na ? pb[i] : pa[i]);
            append(out, cap, line);
        } else if (strcmp(pa[i], pb[i]) != 0) {
            diff_part(pa[i], pb[i], out, cap);
        }
    }
    if (!out[0])
        snprintf(out, cap, "no component differs");
}
