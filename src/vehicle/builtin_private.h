/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The built-in vehicles (one builtin_<name>.c each), listed by builtin.c. */
#ifndef FLATRIDE_BUILTIN_PRIVATE_H
#define FLATRIDE_BUILTIN_PRIVATE_H

#include "flatride/vehicle.h"

extern const fr_builtin fr_builtin_course;
extern const fr_builtin fr_builtin_slide28;
extern const fr_builtin fr_builtin_jaguar;
extern const fr_builtin fr_builtin_mustang;
extern const fr_builtin fr_builtin_lightcar;
extern const fr_builtin fr_builtin_sedan;
extern const fr_builtin fr_builtin_clio;
extern const fr_builtin fr_builtin_lmv;

#endif
