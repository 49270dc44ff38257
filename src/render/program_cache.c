/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linked GL programs on disk between processes (see program_cache.h). */
#include "program_cache.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "flatride/fileio.h"
#include "flatride/hash.h"
#include "flatride_config.h"

/* File: magic, then the binary format and length as little-endian u32, then the binary. */
static const char magic[8] = "FRPROG1";
enum { HEADER_BYTES = 16, MAX_BINARY_BYTES = 16 << 20 };

static bool cache_dir(char *out, size_t cap)
{
    const char *own = getenv("FLATRIDE_CACHE_DIR");
    const char *xdg = getenv("XDG_CACHE_HOME");
    const char *home = getenv("HOME");
    int n;
    if (own)
        n = *own && strcmp(own, "off") ? snprintf(out, cap, "%s/programs", own) : -1;
    else if (xdg && *xdg == '/')
        n = snprintf(out, cap, "%s/flatride/programs", xdg);
    else if (home && *home == '/')
        n = snprintf(out, cap, "%s/.cache/flatride/programs", home);
    else
        n = -1;
    return n > 0 && (size_t)n < cap;
}

void fr_program_cache_init(fr_program_cache *c)
{
    memset(c, 0, sizeof *c);
    GLint formats = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    while (glGetError() != GL_NO_ERROR) /* a driver without the query */
        formats = 0;
    if (formats < 1 || !cache_dir(c->dir, sizeof c->dir))
        return;
    const GLenum names[] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION};
    size_t used = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        const char *s = (const char *)glGetString(names[i]);
        int n = snprintf(c->driver + used, sizeof c->driver - used, "%s\n", s ? s : "");
        if (n < 0 || (size_t)n >= sizeof c->driver - used)
            return;
        used += (size_t)n;
    }
    c->enabled = true;
}

void fr_program_cache_key(const fr_program_cache *c, const char *const *sources, int n_sources,
                          char key_hex[65])
{
    fr_sha256 h;
    fr_sha256_init(&h);
    static const char version[] = "flatride " FLATRIDE_VERSION "\n";
    fr_sha256_update(&h, version, sizeof version);
    fr_sha256_update(&h, c->driver, strlen(c->driver) + 1);
    for (int i = 0; i < n_sources; i++)
        fr_sha256_update(&h, sources[i], strlen(sources[i]) + 1); /* NUL separates */
    fr_sha256_final_hex(&h, key_hex);
}

static bool file_path(const fr_program_cache *c, const char *key_hex, char *out, size_t cap)
{
    int n = snprintf(out, cap, "%s/%s.bin", c->dir, key_hex);
    return n > 0 && (size_t)n < cap;
}

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void put_u32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

bool fr_program_cache_load(const fr_program_cache *c, const char *key_hex, GLuint program)
{
    char path[4200];
    if (!c->enabled || !file_path(c, key_hex, path, sizeof path))
        return false;
    char *data = NULL;
    size_t len = 0;
    fr_error quiet = {0};
    if (fr_file_read_regular(path, MAX_BINARY_BYTES + HEADER_BYTES, &data, &len, &quiet) != FR_OK)
        return false;
    const unsigned char *u = (const unsigned char *)data;
    bool ok = len > HEADER_BYTES && !memcmp(data, magic, sizeof magic) &&
              get_u32(u + 12) == len - HEADER_BYTES;
    if (ok) {
        glProgramBinary(program, (GLenum)get_u32(u + 8), data + HEADER_BYTES,
                        (GLsizei)(len - HEADER_BYTES));
        GLint linked = 0;
        glGetProgramiv(program, GL_LINK_STATUS, &linked);
        ok = linked == GL_TRUE;
        /* a rejected binary (other driver build, damaged file) may leave a GL error */
        while (glGetError() != GL_NO_ERROR)
            ok = false;
    }
    free(data);
    return ok;
}

void fr_program_cache_store(const fr_program_cache *c, const char *key_hex, GLuint program)
{
    char path[4200];
    if (!c->enabled || !file_path(c, key_hex, path, sizeof path))
        return;
    GLint len = 0;
    glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &len);
    if (glGetError() != GL_NO_ERROR || len < 1 || len > MAX_BINARY_BYTES)
        return;
    unsigned char *buf = malloc(HEADER_BYTES + (size_t)len);
    if (!buf)
        return;
    GLsizei got = 0;
    GLenum format = 0;
    glGetProgramBinary(program, len, &got, &format, buf + HEADER_BYTES);
    fr_error quiet = {0};
    if (glGetError() == GL_NO_ERROR && got > 0 && fr_mkdir_p(c->dir, &quiet) == FR_OK) {
        memcpy(buf, magic, sizeof magic);
        put_u32(buf + 8, (uint32_t)format);
        put_u32(buf + 12, (uint32_t)got);
        /* Only a regular file (or none) is replaced: writing into a FIFO or a device that
         * took an entry's name would block or go nowhere. */
        struct stat st;
        if (lstat(path, &st) != 0 || S_ISREG(st.st_mode))
            fr_file_write_atomic(path, buf, HEADER_BYTES + (size_t)got, &quiet);
    }
    free(buf);
}
