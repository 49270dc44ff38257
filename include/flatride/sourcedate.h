/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/sourcedate.h - SOURCE_DATE_EPOCH (reproducible-builds.org): the one date a
 * deterministic output may carry (the report's footer, a PDF's CreationDate).
 */
#ifndef FLATRIDE_SOURCEDATE_H
#define FLATRIDE_SOURCEDATE_H

#include <stdbool.h>
#include <time.h>

#include "flatride/status.h"

/* SOURCE_DATE_EPOCH when set and not empty: *has = true and *t its time. Unset or empty:
 * *has = false. A value that is not a non-negative integer of seconds up to the end of the
 * year 9999 is FR_ERR_INPUT naming it. */
fr_status fr_source_date_epoch(time_t *t, bool *has, fr_error *err);

#endif
