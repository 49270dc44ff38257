/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The parseable unit of a value shown alone (flatride/display_units.h fr_unit_display): the
 * presentation layer names the unit, the parser's table (units.c) holds it. Kept apart from
 * units.c so that the parser does not depend on the presentation layer. */
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/units.h"

const fr_unit *fr_unit_display(fr_unit_kind kind, fr_unit_system system)
{
    const char *name = fr_display_value_unit(system, kind);
    for (size_t i = 0; name && i < fr_unit_count(); i++) {
        const fr_unit *u = fr_unit_at(i);
        if (strcmp(u->name, name) == 0 && u->kind == kind)
            return u;
    }
    return NULL;
}
