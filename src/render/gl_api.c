/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The process's table of GL functions (see gl_api.h).
 *
 * This is the one piece of process-wide state in the renderer, and it is written once: it
 * stands for the loaded library's entry points, which are process-wide by nature (direct
 * linking would keep the same pointers in the GOT). The mutex makes the first load win. */
#include <pthread.h>
#include <stdbool.h>
#include <string.h>

#include "gl_api.h"

static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;
static bool loaded;
static fr_gl_api table;

fr_status fr_gl_api_load(fr_gl_lookup_fn lookup, void *user, fr_error *err)
{
    pthread_mutex_lock(&load_lock);
    fr_status st = FR_OK;
    if (!loaded) {
        fr_gl_api t;
        const char *missing = NULL;
        /* A data pointer from dlsym becomes a function pointer through memcpy: ISO C has no
         * conversion between the two, POSIX guarantees they have the same representation. */
#define FR_GL_LOAD(ret, name, params)                                \
        if (!missing) {                                              \
            void *p = lookup("gl" #name, user);                      \
            if (!p)                                                  \
                missing = "gl" #name;                                \
            _Static_assert(sizeof t.name == sizeof p, "pointer size"); \
            memcpy(&t.name, &p, sizeof p);                           \
        }
        FR_GL_FUNCTIONS(FR_GL_LOAD)
#undef FR_GL_LOAD
        if (missing) {
            st = fr_error_set(err, FR_ERR_RENDER, "the OpenGL library lacks %s", missing);
        } else {
            table = t;
            loaded = true;
        }
    }
    pthread_mutex_unlock(&load_lock);
    return st;
}

const fr_gl_api *fr_gl(void) { return &table; }
