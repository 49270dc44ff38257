/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The registry of built-in vehicles; each one's INI text lives in its own builtin_*.c. */
#include <string.h>

#include "builtin_private.h"

static const fr_builtin *const k_builtins[] = {
    &fr_builtin_course, &fr_builtin_slide28, &fr_builtin_jaguar, &fr_builtin_mustang,
    &fr_builtin_lightcar, &fr_builtin_sedan, &fr_builtin_clio,
    &fr_builtin_lmv,
};

size_t fr_builtin_count(void)
{
    return sizeof k_builtins / sizeof k_builtins[0];
}

const fr_builtin *fr_builtin_at(size_t i)
{
    return i < fr_builtin_count() ? k_builtins[i] : NULL;
}

const fr_builtin *fr_builtin_find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < fr_builtin_count(); i++)
        if (strcmp(k_builtins[i]->name, name) == 0)
            return k_builtins[i];
    return NULL;
}
