/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * help_quantities.c - `flatride help --quantities`: the table of quantity descriptors
 * (flatride/quantity_list.h) as users read it, one line per quantity, so that the listing
 * cannot drift from what the data exports and reports use.
 */
#include "commands.h"

#include "flatride/quantity.h"

/* The kind as a word; the order of fr_quantity_kind. */
static const char *kind_word(fr_quantity_kind kind)
{
    static const char *const words[FR_QK_COUNT_] = {
        [FR_QK_NUMBER] = "number",         [FR_QK_LENGTH] = "length",
        [FR_QK_MASS] = "mass",             [FR_QK_FORCE] = "force",
        [FR_QK_WEIGHT] = "weight",         [FR_QK_TIME] = "time",
        [FR_QK_SPEED] = "speed",           [FR_QK_ACCELERATION] = "acceleration",
        [FR_QK_FREQUENCY] = "frequency",   [FR_QK_STIFFNESS] = "stiffness",
        [FR_QK_DAMPING] = "damping",       [FR_QK_INERTIA] = "inertia",
        [FR_QK_ANGLE] = "angle",           [FR_QK_WAVENUMBER] = "wavenumber",
        [FR_QK_AREA] = "area",             [FR_QK_PER_S2] = "per_s2",
        [FR_QK_ANGLE_DEG] = "angle_deg",   [FR_QK_ELEVATION_PSD] = "elevation_psd",
        [FR_QK_SLOPE_PSD] = "slope_psd",   [FR_QK_ACCEL_PSD] = "accel_psd",
        [FR_QK_PER_S] = "per_s",           [FR_QK_CPM] = "frequency_cpm",
        [FR_QK_PERCENT] = "percent",
    };
    return (unsigned)kind < FR_QK_COUNT_ && words[kind] ? words[kind] : "?";
}

void fr_cli_print_quantities(FILE *f)
{
    for (size_t i = 0; i < fr_quantity_count(); i++) {
        const fr_quantity *q = fr_quantity_at(i);
        /* no name: a value list names it by its figure's note, so the listing has none */
        fprintf(f, "%s\t%s\t%s\t%s\t%s\t%s\n", q->id, kind_word(q->kind), q->si_unit,
                q->name ? q->name : "", q->meaning, q->reference);
    }
}
