/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/status.h - status codes and the error record every fallible call fills.
 *
 * Fallible functions return an fr_status and, when given a non-NULL fr_error*, leave a
 * one-line message in it. The first error is sticky: later fr_error_set() calls on an error
 * that already holds a failure keep the first message (the root cause), like cairo's status.
 * Messages that concern a file start with "file:line: " (fr_error_set_at).
 */
#ifndef FLATRIDE_STATUS_H
#define FLATRIDE_STATUS_H

#include <stddef.h>

#if defined(__GNUC__)
#define FR_PRINTF(fmt_index, first_arg) __attribute__((format(printf, fmt_index, first_arg)))
#else
#define FR_PRINTF(fmt_index, first_arg)
#endif

/* X(name, description): the one list of status codes. */
#define FR_STATUS_LIST(X)                                         \
    X(FR_OK, "success")                                           \
    X(FR_ERR_USAGE, "usage error")                                \
    X(FR_ERR_INPUT, "invalid input")                              \
    X(FR_ERR_IO, "input/output error")                            \
    X(FR_ERR_NOMEM, "out of memory")                              \
    X(FR_ERR_LIMIT, "limit exceeded")                             \
    X(FR_ERR_RENDER, "renderer failure")                          \
    X(FR_ERR_NUMERIC, "numerical failure")                        \
    X(FR_ERR_TEMPLATE, "template error")                          \
    X(FR_ERR_NOT_FOUND, "not found")

typedef enum fr_status {
#define FR_STATUS_ENUM(name, text) name,
    FR_STATUS_LIST(FR_STATUS_ENUM)
#undef FR_STATUS_ENUM
        FR_STATUS_COUNT
} fr_status;

enum { FR_ERROR_MESSAGE_MAX = 1024 };

typedef struct fr_error {
    fr_status status;                     /* FR_OK until the first failure */
    char message[FR_ERROR_MESSAGE_MAX];   /* one line, no trailing newline */
} fr_error;

/* Name ("FR_ERR_INPUT") and description ("invalid input") of a status. */
const char *fr_status_name(fr_status status);
const char *fr_status_text(fr_status status);

/* Reset to FR_OK with an empty message. err may be NULL. */
void fr_error_clear(fr_error *err);

/* Record status + printf-style message unless err already holds a failure. Returns status,
 * so that `return fr_error_set(err, FR_ERR_INPUT, "...")` reads naturally. err may be NULL. */
fr_status fr_error_set(fr_error *err, fr_status status, const char *fmt, ...) FR_PRINTF(3, 4);

/* The same with a "file:line: " prefix (line <= 0 gives "file: "). */
fr_status fr_error_set_at(fr_error *err, fr_status status, const char *file, int line,
                          const char *fmt, ...) FR_PRINTF(5, 6);

/* Prepend "prefix: " to an existing message (adds context while unwinding). */
void fr_error_prefix(fr_error *err, const char *fmt, ...) FR_PRINTF(2, 3);

#endif
