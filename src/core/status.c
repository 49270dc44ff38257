/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const status_names[] = {
#define FR_STATUS_NAME(name, text) #name,
    FR_STATUS_LIST(FR_STATUS_NAME)
#undef FR_STATUS_NAME
};

static const char *const status_texts[] = {
#define FR_STATUS_TEXT(name, text) text,
    FR_STATUS_LIST(FR_STATUS_TEXT)
#undef FR_STATUS_TEXT
};

const char *fr_status_name(fr_status status)
{
    return (unsigned)status < FR_STATUS_COUNT ? status_names[status] : "FR_ERR_UNKNOWN";
}

const char *fr_status_text(fr_status status)
{
    return (unsigned)status < FR_STATUS_COUNT ? status_texts[status] : "unknown status";
}

void fr_error_clear(fr_error *err)
{
    if (err) {
        err->status = FR_OK;
        err->message[0] = '\0';
    }
}

/* Messages are single lines of plain text: newlines from callers' strings would split stderr
 * output, and other control characters (ESC, C1 codes written as UTF-8) would reach the
 * terminal from a hostile file name or value. */
static void flatten_newlines(char *s)
{
    for (unsigned char *p = (unsigned char *)s; *p; p++) {
        if (*p == '\n' || *p == '\r' || *p == '\t')
            *p = ' ';
        else if (*p < 0x20 || *p == 0x7f)
            *p = '?';
        else if (*p == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f)
            p[0] = p[1] = '?', p++;
    }
}

static fr_status set_v(fr_error *err, fr_status status, const char *prefix, const char *fmt,
                       va_list ap)
{
    if (!err || status == FR_OK || err->status != FR_OK)
        return status;
    err->status = status;
    size_t used = (size_t)snprintf(err->message, sizeof err->message, "%s", prefix);
    if (used >= sizeof err->message)
        used = sizeof err->message - 1;
    vsnprintf(err->message + used, sizeof err->message - used, fmt, ap);
    flatten_newlines(err->message);
    return status;
}

fr_status fr_error_set(fr_error *err, fr_status status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    set_v(err, status, "", fmt, ap);
    va_end(ap);
    return status;
}

fr_status fr_error_set_at(fr_error *err, fr_status status, const char *file, int line,
                          const char *fmt, ...)
{
    char prefix[512];
    if (line > 0)
        snprintf(prefix, sizeof prefix, "%s:%d: ", file ? file : "?", line);
    else
        snprintf(prefix, sizeof prefix, "%s: ", file ? file : "?");
    va_list ap;
    va_start(ap, fmt);
    set_v(err, status, prefix, fmt, ap);
    va_end(ap);
    return status;
}

void fr_error_prefix(fr_error *err, const char *fmt, ...)
{
    if (!err || err->status == FR_OK)
        return;
    char prefix[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    /* Compose in a buffer that always fits, then truncate into the record. */
    char joined[sizeof prefix + 2 + FR_ERROR_MESSAGE_MAX];
    snprintf(joined, sizeof joined, "%s: %s", prefix, err->message);
    memcpy(err->message, joined, FR_ERROR_MESSAGE_MAX - 1);
    err->message[FR_ERROR_MESSAGE_MAX - 1] = '\0';
    flatten_newlines(err->message);
}
