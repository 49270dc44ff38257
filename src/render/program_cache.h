/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private to src/render: linked GL programs kept on disk between processes
 * (glGetProgramBinary / glProgramBinary), so that a process skips compiling and linking its
 * shaders: about 0.9x the time of one chart on llvmpipe.
 *
 * A program's file is named by the sha256 of everything that decides its binary: the GL
 * vendor, renderer, version and GLSL version strings, the flatride version and the shader
 * sources. The driver checks its own binaries too (Mesa stores its build id in them), so a
 * stale or damaged file only makes glProgramBinary fail, and the caller compiles as
 * before. The cache is an optimisation and never an error: a missing, unwritable or full
 * directory, a short file or a driver without binary formats all fall back silently.
 *
 * Directory: $FLATRIDE_CACHE_DIR if set (empty or "off": no cache), else
 * $XDG_CACHE_HOME/flatride, else $HOME/.cache/flatride; programs go into programs/ below it.
 * Files are written to a temporary name and renamed into place, so parallel processes never
 * see half a file.
 */
#ifndef FLATRIDE_PROGRAM_CACHE_H
#define FLATRIDE_PROGRAM_CACHE_H

#include <stdbool.h>

#include "gl_api.h"

typedef struct fr_program_cache {
    bool enabled;   /* a directory and a driver with program binaries */
    char dir[4096]; /* .../flatride/programs */
    char driver[512]; /* vendor, renderer, versions: part of every key */
} fr_program_cache;

/* Find the directory and ask the current context whether it has binary formats. */
void fr_program_cache_init(fr_program_cache *c);

/* The key of a program: sha256 hex of the driver strings and the given sources (in order;
 * n_sources strings). */
void fr_program_cache_key(const fr_program_cache *c, const char *const *sources, int n_sources,
                          char key_hex[65]);

/* Load the cached binary of key into program (a fresh glCreateProgram); true when the
 * program is then linked. On false, program is untouched enough to attach and link. */
bool fr_program_cache_load(const fr_program_cache *c, const char *key_hex, GLuint program);

/* Store the binary of a linked program (one made with
 * GL_PROGRAM_BINARY_RETRIEVABLE_HINT). Failures are ignored. */
void fr_program_cache_store(const fr_program_cache *c, const char *key_hex, GLuint program);

#endif
