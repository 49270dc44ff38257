/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The system matrices (M, C, K of a multi-DOF model) in the document's unit system.
 *
 * An entry's unit depends on the kinds of its row and column coordinates: two translations
 * (bounce, wheels: m), a translation and a rotation (pitch, roll: rad), or two rotations; the
 * presentation layer names it (fr_display_matrix_unit): a mixed entry is the force unit per
 * radian, which is also the moment unit per length, so the symmetric matrix stays symmetric.
 * The data export keeps SI. */
#include <math.h>
#include <stdio.h>

#include "report_private.h"
#include "flatride/dataset.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "flatride/vehicle.h"

enum { TT, TR, RR };

typedef struct matrix_units {
    fr_table_matrix table;      /* the data table's kind */
    const char *name;           /* "Mass matrix M" */
    fr_display_matrix matrix;   /* its entries' units: the display-units layer's */
} matrix_units;

static const matrix_units k_matrices[] = {
    {FR_TABLE_MASS_MATRIX, "Mass matrix M", FR_MATRIX_MASS},
    {FR_TABLE_DAMPING_MATRIX, "Damping matrix C", FR_MATRIX_DAMPING},
    {FR_TABLE_STIFFNESS_MATRIX, "Stiffness matrix K", FR_MATRIX_STIFFNESS},
};

/* Never NULL for a matrix table: the mass matrix's units stand in for an unknown kind. */
static const matrix_units *find(fr_table_matrix table)
{
    for (size_t i = 0; i < sizeof k_matrices / sizeof k_matrices[0]; i++)
        if (k_matrices[i].table == table)
            return &k_matrices[i];
    return &k_matrices[0];
}

void rp_matrix_cell(const fr_vehicle *v, fr_table_matrix matrix, int rotations, double si,
                    char *buf, size_t n)
{
    const fr_display_unit *u =
        fr_display_matrix_unit(fr_vehicle_unit_system(v), find(matrix)->matrix, rotations);
    double shown = si / u->si_per_unit;
    if (shown == 0.0 || fabs(si) < 1e-9) {
        snprintf(buf, n, "0"); /* no coupling: a unit would only crowd the table */
        return;
    }
    char num[64];
    fr_fmt_sig(shown, 4, num, sizeof num);
    snprintf(buf, n, "%s %s", num, u->text);
}

void rp_matrix_caption(const fr_vehicle *v, fr_table_matrix matrix, bool has_rotation,
                       char *buf, size_t n)
{
    const matrix_units *m = find(matrix);
    const fr_unit_system sys = fr_vehicle_unit_system(v);
    const fr_display_unit *u[3] = {fr_display_matrix_unit(sys, m->matrix, TT),
                                   fr_display_matrix_unit(sys, m->matrix, TR),
                                   fr_display_matrix_unit(sys, m->matrix, RR)};
    if (!has_rotation) {
        snprintf(buf, n, "%s of M q'' + C q' + K q = road input, in %s (every coordinate a "
                 "displacement)", m->name, u[TT]->text);
        return;
    }
    snprintf(buf, n,
             "%s of M q'' + C q' + K q = road input, each entry in its own unit: %s between "
             "two displacements (bounce, wheels), %s between a displacement and a rotation, %s "
             "between two rotations (pitch, roll)",
             m->name, u[TT]->text, u[TR]->text, u[RR]->text);
}
