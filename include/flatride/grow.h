/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/grow.h - the one growable-array step: make room for `need` elements by doubling.
 */
#ifndef FLATRIDE_GROW_H
#define FLATRIDE_GROW_H

#include <stddef.h>

#include "flatride/status.h"

/* Make the array *items (elements of elem_bytes, room for *cap of them) hold at least need:
 * the room doubles from *cap, or from first_cap when it is 0, until need fits. FR_OK (also
 * when it fits already); FR_ERR_LIMIT when the bytes would overflow size_t; FR_ERR_NOMEM
 * when realloc fails. On failure *items and *cap are as they were (the array stays valid).
 * No message is set: the caller says what grew. */
fr_status fr_grow(void **items, size_t *cap, size_t need, size_t elem_bytes, size_t first_cap);

#endif
