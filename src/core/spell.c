/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/spell.h"

#include <string.h>

size_t fr_edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63)
        return 99;
    size_t row[64];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = diag + cost;
            if (row[j] + 1 < best)
                best = row[j] + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

size_t fr_spell_limit(const char *name)
{
    return strlen(name) / 3 + 2;
}

const char *fr_spell_nearest(const char *typed, const char *(*name_at)(const void *ctx, size_t i),
                             const void *ctx, size_t n)
{
    const char *best = NULL;
    size_t best_d = fr_spell_limit(typed) + 1;
    for (size_t i = 0; i < n; i++) {
        const char *name = name_at(ctx, i);
        if (!name)
            continue;
        size_t d = fr_edit_distance(typed, name);
        if (d == 0)
            return NULL;
        if (d < best_d) {
            best_d = d;
            best = name;
        }
    }
    return best;
}
