/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The quantity descriptors (flatride/quantity.h), defined from the one list. */
#include "flatride/quantity.h"

#include <stdio.h>
#include <string.h>

#define FR_QUANTITY(stem, suffix, kind, flags, name, short_name, symbol, si_unit, meaning, ref) \
    const fr_quantity FR_Q_##stem##suffix = {#stem #suffix, #stem, #suffix, kind, flags, name,   \
                                             short_name, symbol, si_unit, meaning, ref};
#include "flatride/quantity_list.h"
#undef FR_QUANTITY

#define FR_QUANTITY(stem, suffix, kind, flags, name, short_name, symbol, si_unit, meaning, ref) \
    &FR_Q_##stem##suffix,
static const fr_quantity *const k_all[] = {
#include "flatride/quantity_list.h"
};
#undef FR_QUANTITY

size_t fr_quantity_count(void)
{
    return sizeof k_all / sizeof k_all[0];
}

const fr_quantity *fr_quantity_at(size_t i)
{
    return i < fr_quantity_count() ? k_all[i] : NULL;
}

const fr_quantity *fr_quantity_find(const char *id)
{
    for (size_t i = 0; id && i < fr_quantity_count(); i++)
        if (strcmp(k_all[i]->id, id) == 0)
            return k_all[i];
    return NULL;
}

void fr_quantity_member_key(const fr_quantity *q, int index, char *buf, size_t size)
{
    snprintf(buf, size, "%s_%d%s", q->stem, index, q->unit_suffix);
}

bool fr_quantity_key_fits(const fr_quantity *q, const char *key)
{
    size_t lk = key ? strlen(key) : 0, ls = strlen(q->unit_suffix);
    return lk > ls && strcmp(key + lk - ls, q->unit_suffix) == 0;
}
