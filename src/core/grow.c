/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/grow.h"

#include <stdint.h>
#include <stdlib.h>

fr_status fr_grow(void **items, size_t *cap, size_t need, size_t elem_bytes, size_t first_cap)
{
    if (need <= *cap)
        return FR_OK;
    size_t c = *cap ? *cap : (first_cap ? first_cap : 1);
    while (c < need) {
        if (c > SIZE_MAX / 2)
            return FR_ERR_LIMIT;
        c *= 2;
    }
    if (elem_bytes && c > SIZE_MAX / elem_bytes)
        return FR_ERR_LIMIT;
    void *p = realloc(*items, c * elem_bytes);
    if (!p)
        return FR_ERR_NOMEM;
    *items = p;
    *cap = c;
    return FR_OK;
}
