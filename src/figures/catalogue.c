/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <string.h>

#include "flatride/spell.h"

#include "catalogue_parts.h"
#include "flatride/figures.h"

/* Each area returns its own const array; the catalogue is their concatenation in the order
 * the report uses (course order). Add a part here and in catalogue_parts.h. */
typedef const fr_figure_def *(*part_fn)(size_t *count);

static const part_fn parts[] = {
    fr_figures_part_quarter,
    fr_figures_part_pitch,
    fr_figures_part_basic,
    fr_figures_part_demo,
};

size_t fr_figure_summary(const fr_figure_def *def, bool course_ref, char *out, size_t out_size)
{
    return fr_title_compose(&def->summary, &(fr_title_options){.course_ref = course_ref}, out,
                            out_size);
}

size_t fr_catalogue_count(void)
{
    size_t total = 0;
    for (size_t p = 0; p < sizeof parts / sizeof parts[0]; p++) {
        size_t n = 0;
        parts[p](&n);
        total += n;
    }
    return total;
}

const fr_figure_def *fr_catalogue_at(size_t i)
{
    for (size_t p = 0; p < sizeof parts / sizeof parts[0]; p++) {
        size_t n = 0;
        const fr_figure_def *defs = parts[p](&n);
        if (i < n)
            return &defs[i];
        i -= n;
    }
    return NULL;
}

const fr_figure_def *fr_catalogue_find(const char *name)
{
    for (size_t i = 0, n = fr_catalogue_count(); i < n; i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        if (strcmp(d->name, name) == 0)
            return d;
    }
    return NULL;
}

const fr_figure_def *fr_catalogue_nearest(const char *name, bool figures_only)
{
    const fr_figure_def *best = NULL;
    size_t limit = fr_spell_limit(name), best_d = limit + 1;
    for (size_t i = 0, n = fr_catalogue_count(); i < n; i++) {
        const fr_figure_def *d = fr_catalogue_at(i);
        if (figures_only && d->kind != FR_ITEM_FIGURE)
            continue;
        size_t dist = fr_edit_distance(name, d->name);
        if (dist < best_d)
            best_d = dist, best = d;
    }
    return best;
}
