/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/spell.h - "did you mean": the nearest of a set of names to a misspelt one, for
 * messages about unknown keys, sections, figures.
 */
#ifndef FLATRIDE_SPELL_H
#define FLATRIDE_SPELL_H

#include <stddef.h>

/* Levenshtein distance (insertions, deletions, substitutions; bytes, case counts). Strings
 * longer than 63 bytes are never near anything: 99. */
size_t fr_edit_distance(const char *a, const char *b);

/* The largest distance worth suggesting for a name typed as `name`: a third of its length
 * plus two (so "gian" -> "gain", but "x" suggests nothing far). */
size_t fr_spell_limit(const char *name);

/* The nearest of n names (name_at(ctx, i), NULLs skipped) to typed within fr_spell_limit,
 * the first on a tie; NULL when none is near or typed is one of them. */
const char *fr_spell_nearest(const char *typed, const char *(*name_at)(const void *ctx, size_t i),
                             const void *ctx, size_t n);

#endif
