/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/sourcedate.h"

#include <errno.h>
#include <stdlib.h>

fr_status fr_source_date_epoch(time_t *t, bool *has, fr_error *err)
{
    *has = false;
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    if (!sde || !*sde)
        return FR_OK;
    for (const char *p = sde; *p; p++)
        if (*p < '0' || *p > '9')
            return fr_error_set(err, FR_ERR_INPUT,
                                "SOURCE_DATE_EPOCH='%s' is not a number of seconds", sde);
    errno = 0;
    unsigned long long v = strtoull(sde, NULL, 10);
    if (errno || v > 253402300799ULL) /* 9999-12-31T23:59:59Z */
        return fr_error_set(err, FR_ERR_INPUT, "SOURCE_DATE_EPOCH='%s' is out of range", sde);
    *t = (time_t)v;
    *has = true;
    return FR_OK;
}
