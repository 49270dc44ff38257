/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Base64 for data: URIs and the reproducible report date. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flatride/report.h"
#include "flatride/sourcedate.h"

void fr_base64_append(fr_strbuf *out, const void *data, size_t n)
{
    static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const uint8_t *p = data;
    if (n > (SIZE_MAX / 4) * 3 - 3 || !fr_strbuf_reserve(out, (n + 2) / 3 * 4 + 1))
        return;
    char *w = out->data + out->len;
    size_t i = 0;
    for (; i + 3 <= n; i += 3) {
        uint32_t v = (uint32_t)p[i] << 16 | (uint32_t)p[i + 1] << 8 | p[i + 2];
        *w++ = alphabet[v >> 18];
        *w++ = alphabet[(v >> 12) & 63];
        *w++ = alphabet[(v >> 6) & 63];
        *w++ = alphabet[v & 63];
    }
    if (i < n) {
        uint32_t v = (uint32_t)p[i] << 16 | (i + 1 < n ? (uint32_t)p[i + 1] << 8 : 0);
        *w++ = alphabet[v >> 18];
        *w++ = alphabet[(v >> 12) & 63];
        *w++ = i + 1 < n ? alphabet[(v >> 6) & 63] : '=';
        *w++ = '=';
    }
    *w = '\0';
    out->len = (size_t)(w - out->data);
}

fr_status fr_report_date(char buf[11], fr_error *err)
{
    time_t t;
    bool has;
    if (fr_source_date_epoch(&t, &has, err) != FR_OK)
        return err->status;
    if (!has)
        t = time(NULL);
    struct tm tm;
    if (!gmtime_r(&t, &tm) || strftime(buf, 11, "%Y-%m-%d", &tm) != 10)
        return fr_error_set(err, FR_ERR_INPUT, "cannot format the date");
    return FR_OK;
}
