/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The mass, stiffness and damping matrices of a multi-DOF model as data tables, so that a
 * reader can check them against the paper's (seed 002 prints the 7-DOF ones). */
#include <stdio.h>

#include "fig_pitch.h"

/* title: what the matrix is; si: the SI units of its entries, which the exported title
 * states after it; matrix: its kind, which with the coordinates' kinds decides each entry's
 * unit in a document. */
static void matrix_table(fr_dataset *data, const fr_mdof_system *s, const char *name,
                         const char *title, const char *si, fr_table_matrix matrix,
                         const double (*a)[FR_MDOF_MAX_DOF])
{
    bool rotation[FR_MDOF_MAX_DOF];
    const char *hdr[1 + FR_MDOF_MAX_DOF];
    hdr[0] = "row";
    for (int j = 0; j < s->n; j++) {
        hdr[1 + j] = s->dof_name[j]; /* no unit: mixed per entry, the title names them */
        rotation[j] = fr_dof_is_rotation(s->kind[j]);
    }
    size_t t = 0;
    fr_dataset_add_table(data, name, title, (size_t)(1 + s->n), hdr, NULL, &t);
    fr_dataset_table_set_si_units(data, t, si);
    fr_dataset_table_set_matrix(data, t, matrix, rotation);
    for (int i = 0; i < s->n; i++) {
        fr_dataset_table_text(data, t, s->dof_name[i]);
        for (int j = 0; j < s->n; j++)
            fr_dataset_table_number_sig(data, t, a[i][j], 6);
    }
}

void fp_add_system_matrices(const fr_mdof_system *s, fr_dataset *data)
{
    matrix_table(data, s, "mass_matrix", "Mass matrix M of M q'' + C q' + K q = road input",
                 "kg, kg\xc2\xb7m\xc2\xb2", FR_TABLE_MASS_MATRIX, s->M);
    matrix_table(data, s, "stiffness_matrix", "Stiffness matrix K",
                 "N/m, N/rad, N\xc2\xb7m/rad", FR_TABLE_STIFFNESS_MATRIX, s->K);
    matrix_table(data, s, "damping_matrix", "Damping matrix C",
                 "N\xc2\xb7s/m, N\xc2\xb7s/rad, N\xc2\xb7m\xc2\xb7s/rad", FR_TABLE_DAMPING_MATRIX,
                 s->C);
    fr_dataset_add_note_as(data, FR_NOTE_EXPORT, "matrix_units",
                        "SI; q = bounce (m), pitch (rad, nose up), roll (rad, left up), wheels "
                        "(m): M in kg, kg*m^2; K in N/m, N/rad, N*m/rad; C in N*s/m, N*s/rad, "
                        "N*m*s/rad");
}
