/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride/hash.h - SHA-256 (Nettle underneath) with hex output. */
#ifndef FLATRIDE_HASH_H
#define FLATRIDE_HASH_H

#include <stddef.h>
#include <stdint.h>

#include "flatride/status.h"

enum { FR_SHA256_BYTES = 32, FR_SHA256_HEX = 65 /* 64 hex digits + NUL */ };

typedef struct fr_sha256 {
    uint64_t state[16]; /* opaque storage for Nettle's sha256_ctx (checked at compile time) */
} fr_sha256;

void fr_sha256_init(fr_sha256 *h);
void fr_sha256_update(fr_sha256 *h, const void *data, size_t n_bytes);
/* Lower-case hex digest into hex[FR_SHA256_HEX]. */
void fr_sha256_final_hex(fr_sha256 *h, char hex[FR_SHA256_HEX]);

void fr_sha256_hex(const void *data, size_t n_bytes, char hex[FR_SHA256_HEX]);
fr_status fr_sha256_file_hex(const char *path, char hex[FR_SHA256_HEX], fr_error *err);

#endif
