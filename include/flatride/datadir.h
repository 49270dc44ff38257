/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/datadir.h - where fonts and templates live at run time.
 * Order: $FLATRIDE_DATA_DIR; <dir of the executable>/../share/flatride (install and build
 * trees share this layout); the build tree's stage directory (tests run from the build).
 */
#ifndef FLATRIDE_DATADIR_H
#define FLATRIDE_DATADIR_H

#include <stddef.h>

#include "flatride/status.h"

fr_status fr_data_dir(char *buf, size_t buf_size, fr_error *err);

/* given when not NULL, else fr_data_dir()/name ("fonts", "templates"), into buf: the one
 * lookup of a data folder that an option may name instead. */
fr_status fr_data_subdir(const char *given, const char *name, char *buf, size_t buf_size,
                         fr_error *err);

#endif
