/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/hash.h"

#include <errno.h>
#include <nettle/sha2.h>
#include <stdio.h>
#include <string.h>

_Static_assert(sizeof(struct sha256_ctx) <= sizeof(fr_sha256), "fr_sha256 too small");

void fr_sha256_init(fr_sha256 *h)
{
    sha256_init((struct sha256_ctx *)h);
}

void fr_sha256_update(fr_sha256 *h, const void *data, size_t n)
{
    sha256_update((struct sha256_ctx *)h, n, data);
}

void fr_sha256_final_hex(fr_sha256 *h, char hex[FR_SHA256_HEX])
{
    uint8_t d[SHA256_DIGEST_SIZE];
    sha256_digest((struct sha256_ctx *)h, sizeof d, d);
    static const char digits[] = "0123456789abcdef";
    for (size_t i = 0; i < sizeof d; i++) {
        hex[2 * i] = digits[d[i] >> 4];
        hex[2 * i + 1] = digits[d[i] & 15];
    }
    hex[64] = '\0';
}

void fr_sha256_hex(const void *data, size_t n, char hex[FR_SHA256_HEX])
{
    fr_sha256 h;
    fr_sha256_init(&h);
    fr_sha256_update(&h, data, n);
    fr_sha256_final_hex(&h, hex);
}

fr_status fr_sha256_file_hex(const char *path, char hex[FR_SHA256_HEX], fr_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return fr_error_set(err, FR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    fr_sha256 h;
    fr_sha256_init(&h);
    unsigned char buf[65536];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, f)) > 0)
        fr_sha256_update(&h, buf, got);
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return fr_error_set(err, FR_ERR_IO, "%s: read error", path);
    fr_sha256_final_hex(&h, hex);
    return FR_OK;
}
