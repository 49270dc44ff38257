/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * png_writer.h - the check's images (the new render, its baseline copy, a diff) encoded and
 * written on worker threads (check --jobs N) while the next figure is drawn on the thread
 * that owns the GL context. Each image goes to files of its own, so the bytes written do not
 * depend on the timing or the number of threads; the first failed write (in submission
 * order) is the run's error.
 */
#ifndef FLATRIDE_CHECK_PNG_WRITER_H
#define FLATRIDE_CHECK_PNG_WRITER_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/image.h"
#include "flatride/status.h"

typedef struct fr_check_png_writer fr_check_png_writer;

/* n_threads (1..8) writer threads; images drawn into come from and go back to a pool. */
fr_check_png_writer *fr_check_png_writer_start(size_t n_threads, fr_error *err);
/* An image to draw the next figure into (from the pool). */
fr_image *fr_check_png_writer_image(fr_check_png_writer *w, fr_error *err);
/* Write img (taken: back to the pool afterwards, or destroyed when not pooled) to path and,
 * when also is not NULL, to also. FR_OK, or the first earlier write's error. */
fr_status fr_check_png_writer_submit(fr_check_png_writer *w, fr_image *img, bool pooled,
                                     const char *path, const char *also, fr_error *err);
/* Write what is queued and stop (NULL: a no-op); the first write error, if any. */
fr_status fr_check_png_writer_finish(fr_check_png_writer *w, fr_error *err);

#endif
