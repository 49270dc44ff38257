/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared between the files of src/check/ only. */
#ifndef FLATRIDE_CHECK_PRIVATE_H
#define FLATRIDE_CHECK_PRIVATE_H

#include "flatride/check.h"
#include "flatride/strbuf.h"

/* FR_OK when img is a usable view (non-NULL pixels, sizes >= 1 and <= 65535, stride large
 * enough); otherwise FR_ERR_INPUT naming `what`. */
fr_status fr_check_image_valid(const fr_check_image *img, const char *what, fr_error *err);

/* Luma of one RGB pixel (ITU-R BT.601 weights, as in the reference SSIM code). */
static inline double fr_check_luma(const uint8_t *px)
{
    return 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2];
}

/* fr_check_ssim that also gives the centre of the worst window (min_x, min_y may be NULL). */
fr_status fr_check_ssim_at(const fr_check_image *a, const fr_check_image *b, double *mean,
                           double *min_window, int *min_x, int *min_y, fr_error *err);

/* The manifest text exactly as fr_check_manifest_save writes it (appended to sb). */

fr_status fr_check_manifest_format(const fr_check_manifest *m, fr_strbuf *sb);

#endif
