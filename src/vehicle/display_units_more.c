/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The presentation units that are not one kind's (flatride/display_units.h): a unit system's
 * name and the units it speaks, and the units of system-matrix entries that couple a
 * translation with a rotation. Built on the display-units table (display_units.c) wherever
 * the table has the unit; the rows here are the rotation couplings only it lacks. */
#include <stdio.h>

#include "flatride/display_units.h"

const char *fr_display_system_label(fr_unit_system system)
{
    return system == FR_UNITS_IMPERIAL ? "imperial" : "SI";
}

void fr_display_system_summary(fr_unit_system system, char *buf, size_t n)
{
    snprintf(buf, n, "%s (%s, %s, %s, %s)", fr_display_system_label(system),
             fr_display_unit_of(system, FR_KIND_LENGTH, FR_SCALE_PART)->text,
             fr_display_unit_of(system, FR_KIND_LENGTH, FR_SCALE_BODY)->text,
             fr_display_unit_of(system, FR_KIND_MASS, FR_SCALE_PART)->text,
             fr_display_unit_of(system, FR_KIND_SPEED, FR_SCALE_PART)->text);
}

/* [matrix][rotations - 1]: an entry between a displacement and a rotation (the force unit per
 * radian, also the moment unit per length) and between two rotations (the moment unit per
 * radian); the mass matrix's rotation-rotation entry is the inertia kind's unit. */
static const fr_display_unit k_si_coupled[3][2] = {
    [FR_MATRIX_MASS] = {{"kg*m", "kg\xc2\xb7m", 1.0}, {"", "", 0.0}},
    [FR_MATRIX_DAMPING] = {{"N*s/rad", "N\xc2\xb7s/rad", 1.0},
                           {"N*m*s/rad", "N\xc2\xb7m\xc2\xb7s/rad", 1.0}},
    [FR_MATRIX_STIFFNESS] = {{"N/rad", "N/rad", 1.0}, {"N*m/rad", "N\xc2\xb7m/rad", 1.0}},
};
static const fr_display_unit k_imperial_coupled[3][2] = {
    [FR_MATRIX_MASS] = {{"lb*s^2", "lb\xc2\xb7s\xc2\xb2", FR_LBF_N}, {"", "", 0.0}},
    [FR_MATRIX_DAMPING] = {{"lb*s/rad", "lb\xc2\xb7s/rad", FR_LBF_N},
                           {"lb*ft*s/rad", "lb\xc2\xb7" "ft\xc2\xb7s/rad", FR_LBF_N * FR_FT_M}},
    [FR_MATRIX_STIFFNESS] = {{"lb/rad", "lb/rad", FR_LBF_N},
                             {"lb*ft/rad", "lb\xc2\xb7" "ft/rad", FR_LBF_N * FR_FT_M}},
};

const fr_display_unit *fr_display_matrix_unit(fr_unit_system system, fr_display_matrix matrix,
                                              int rotations)
{
    static const int kind[3] = {
        [FR_MATRIX_MASS] = FR_KIND_MASS,
        [FR_MATRIX_DAMPING] = FR_KIND_DAMPING,
        [FR_MATRIX_STIFFNESS] = FR_KIND_STIFFNESS,
    };
    if ((int)matrix < 0 || matrix > FR_MATRIX_STIFFNESS || rotations < 0 || rotations > 2)
        return NULL;
    if (rotations == 0)
        return fr_display_unit_of(system, kind[matrix], FR_SCALE_PART);
    if (rotations == 2 && matrix == FR_MATRIX_MASS)
        return fr_display_unit_of(system, FR_KIND_INERTIA, FR_SCALE_PART);
    const fr_display_unit(*t)[2] = system == FR_UNITS_IMPERIAL ? k_imperial_coupled : k_si_coupled;
    return &t[matrix][rotations - 1];
}
