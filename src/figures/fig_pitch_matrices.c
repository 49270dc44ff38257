/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The mass, stiffness and damping matrices of a multi-DOF model as data tables, so that a
 * reader can check them against the paper's (seed 002 prints the 7-DOF ones). */
#include <stdio.h>

#include "fig_pitch.h"

static void matrix_table(fr_dataset *data, const fr_mdof_system *s, const char *name,
                         const char *title, const double (*a)[FR_MDOF_MAX_DOF])
{
    const char *hdr[1 + FR_MDOF_MAX_DOF];
    const char *un[1 + FR_MDOF_MAX_DOF];
    hdr[0] = "row";
    un[0] = "";
    for (int j = 0; j < s->n; j++) {
        hdr[1 + j] = s->dof_name[j];
        un[1 + j] = ""; /* mixed per entry: the title and the note name them */
    }
    size_t t = 0;
    fr_dataset_add_table(data, name, title, (size_t)(1 + s->n), hdr, un, &t);
    for (int i = 0; i < s->n; i++) {
        fr_dataset_table_text(data, t, s->dof_name[i]);
        for (int j = 0; j < s->n; j++)
            fr_dataset_table_number_sig(data, t, a[i][j], 6);
    }
}

void fp_add_system_matrices(const fr_mdof_system *s, fr_dataset *data)
{
    matrix_table(data, s, "mass_matrix",
                 "Mass matrix M of M q'' + C q' + K q = road input, SI: kg, kg\xc2\xb7m\xc2\xb2",
                 s->M);
    matrix_table(data, s, "stiffness_matrix",
                 "Stiffness matrix K, SI: N/m, N/rad, N\xc2\xb7m/rad", s->K);
    matrix_table(data, s, "damping_matrix",
                 "Damping matrix C, SI: N\xc2\xb7s/m, N\xc2\xb7s/rad, N\xc2\xb7m\xc2\xb7s/rad",
                 s->C);
    fr_dataset_add_note(data, "matrix_units",
                        "SI; q = bounce (m), pitch (rad, nose up), roll (rad, left up), wheels "
                        "(m): M in kg, kg*m^2; K in N/m, N/rad, N*m/rad; C in N*s/m, N*s/rad, "
                        "N*m*s/rad");
}
