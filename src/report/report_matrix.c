/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The system matrices (M, C, K of a multi-DOF model) in the document's unit system.
 *
 * An entry's unit depends on the kinds of its row and column coordinates: two translations
 * (bounce, wheels: m), a translation and a rotation (pitch, roll: rad), or two rotations.
 * Translation-translation entries take the presentation layer's unit of the kind (mass,
 * damping, stiffness); rotation-rotation entries its inertia (M) or the moment unit the
 * inertia is built on (lb·ft, N·m); a mixed entry is the force unit per radian, which is also
 * the moment unit per length, so the symmetric matrix stays symmetric. The data export
 * keeps SI. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_private.h"
#include "flatride/display_units.h"
#include "flatride/multidof.h"
#include "flatride/numfmt.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

enum { TT, TR, RR };

typedef struct block_unit {
    const char *text;
    double si_per_unit;
} block_unit;

typedef struct matrix_units {
    const char *table;     /* data table name */
    const char *name;      /* "Mass matrix M" */
    block_unit si[3], imperial[3];
} matrix_units;

static const matrix_units k_matrices[] = {
    {"mass_matrix", "Mass matrix M",
     {{"kg", 1.0}, {"kg\xc2\xb7m", 1.0}, {"kg\xc2\xb7m\xc2\xb2", 1.0}},
     {{"lb", FR_LB_KG}, {"lb\xc2\xb7s\xc2\xb2", FR_LBF_N},
      {"lb\xc2\xb7" "ft\xc2\xb7s\xc2\xb2", FR_LBF_N * FR_FT_M}}},
    {"damping_matrix", "Damping matrix C",
     {{"N\xc2\xb7s/m", 1.0}, {"N\xc2\xb7s/rad", 1.0}, {"N\xc2\xb7m\xc2\xb7s/rad", 1.0}},
     {{"lb\xc2\xb7s/in", FR_LBF_N / FR_IN_M}, {"lb\xc2\xb7s/rad", FR_LBF_N},
      {"lb\xc2\xb7" "ft\xc2\xb7s/rad", FR_LBF_N * FR_FT_M}}},
    {"stiffness_matrix", "Stiffness matrix K",
     {{"N/mm", 1e3}, {"N/rad", 1.0}, {"N\xc2\xb7m/rad", 1.0}},
     {{"lb/in", FR_LBF_N / FR_IN_M}, {"lb/rad", FR_LBF_N}, {"lb\xc2\xb7" "ft/rad", FR_LBF_N * FR_FT_M}}},
};

static const matrix_units *find(const char *table)
{
    for (size_t i = 0; table && i < sizeof k_matrices / sizeof k_matrices[0]; i++)
        if (strcmp(k_matrices[i].table, table) == 0)
            return &k_matrices[i];
    return NULL;
}

bool rp_matrix_table(const char *table)
{
    return find(table) != NULL;
}

bool rp_dof_is_rotation(const char *dof_name)
{
    fr_dof_kind kind;
    return fr_dof_kind_named(dof_name, &kind) && fr_dof_is_rotation(kind);
}

static const block_unit *unit_of(const fr_vehicle *v, const matrix_units *m, const char *row,
                                 const char *col)
{
    int b = rp_dof_is_rotation(row) + rp_dof_is_rotation(col);
    return fr_vehicle_unit_system(v) == FR_UNITS_IMPERIAL ? &m->imperial[b] : &m->si[b];
}

void rp_matrix_cell(const fr_vehicle *v, const char *table, const char *row_dof,
                    const char *col_dof, double si, char *buf, size_t n)
{
    const matrix_units *m = find(table);
    const block_unit *u = unit_of(v, m, row_dof, col_dof);
    double shown = si / u->si_per_unit;
    if (shown == 0.0 || fabs(si) < 1e-9) {
        snprintf(buf, n, "0"); /* no coupling: a unit would only crowd the table */
        return;
    }
    char num[64];
    fr_fmt_sig(shown, 4, num, sizeof num);
    snprintf(buf, n, "%s %s", num, u->text);
}

void rp_matrix_caption(const fr_vehicle *v, const char *table, bool has_rotation, char *buf,
                       size_t n)
{
    const matrix_units *m = find(table);
    const block_unit *u = fr_vehicle_unit_system(v) == FR_UNITS_IMPERIAL ? m->imperial : m->si;
    if (!has_rotation) {
        snprintf(buf, n, "%s of M q'' + C q' + K q = road input, in %s (every coordinate a "
                 "displacement)", m->name, u[TT].text);
        return;
    }
    snprintf(buf, n,
             "%s of M q'' + C q' + K q = road input, each entry in its own unit: %s between "
             "two displacements (bounce, wheels), %s between a displacement and a rotation, %s "
             "between two rotations (pitch, roll)",
             m->name, u[TT].text, u[TR].text, u[RR].text);
}
