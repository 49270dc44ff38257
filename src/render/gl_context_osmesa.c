/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OSMesa context: the only file that knows about OSMesa (see gl_backend.h).
 *
 * libOSMesa is opened with dlopen when the first context is made, not linked: it pulls in
 * libLLVM, whose loading and relocation cost a process about 70 ms and 50 MB before main,
 * which `data`, `list` and the like never need. The library is never closed (Mesa's
 * threads and atexit handlers outlive any one context). */
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "flatride_config.h"
#include "gl_api.h"
#include "gl_backend.h"

/* OSMesa needs a client colour buffer to make a context current; the renderer never draws
 * into it (it uses its own FBO), so a tiny one is enough. */
enum { DUMMY_SIDE_PX = 4 };

typedef OSMesaContext (*create_attribs_fn)(const int *attribs, OSMesaContext share);
typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_fn)(OSMesaContext);
typedef OSMESAproc (*get_proc_fn)(const char *);

struct fr_gl_context {
    void *lib; /* dlopen handle of libOSMesa */
    create_attribs_fn create_attribs;
    make_current_fn make_current;
    destroy_fn destroy;
    get_proc_fn get_proc;
    OSMesaContext ctx;
    unsigned char dummy[DUMMY_SIDE_PX * DUMMY_SIDE_PX * 4];
};

static fr_status osmesa_make_current(fr_gl_context *c, fr_error *err)
{
    if (!c->make_current(c->ctx, c->dummy, GL_UNSIGNED_BYTE, DUMMY_SIDE_PX, DUMMY_SIDE_PX))
        return fr_error_set(err, FR_ERR_RENDER, "OSMesaMakeCurrent failed");
    return FR_OK;
}

static void osmesa_destroy(fr_gl_context *c)
{
    if (!c)
        return;
    if (c->ctx) {
        /* release the current binding first so that OSMesa can free its framebuffer */
        c->make_current(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        c->destroy(c->ctx);
    }
    free(c);
}

/* dlsym gives a data pointer; POSIX guarantees it converts to a function pointer, ISO C has
 * no such conversion, so the bytes are copied. */
static bool symbol(void *lib, const char *name, void *fn_out, size_t fn_size)
{
    void *p = dlsym(lib, name);
    if (!p || fn_size != sizeof p)
        return false;
    memcpy(fn_out, &p, sizeof p);
    return true;
}

/* GL entry points: OSMesa's own dispatch first (it knows every GL function), then the
 * library's exported symbols. */
static void *lookup_gl(const char *name, void *user)
{
    fr_gl_context *c = user;
    OSMESAproc f = c->get_proc(name);
    void *p = NULL;
    if (f) {
        _Static_assert(sizeof f == sizeof p, "function and data pointers differ in size");
        memcpy(&p, &f, sizeof p);
        return p;
    }
    return dlsym(c->lib, name);
}

static fr_status load_library(fr_gl_context *c, fr_error *err)
{
    c->lib = dlopen(FLATRIDE_OSMESA_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
    if (!c->lib) {
        const char *why = dlerror();
        return fr_error_set(err, FR_ERR_RENDER, "cannot load %s (apt-get install libosmesa6): %s",
                            FLATRIDE_OSMESA_LIBRARY, why ? why : "unknown error");
    }
    if (!symbol(c->lib, "OSMesaCreateContextAttribs", &c->create_attribs,
                sizeof c->create_attribs) ||
        !symbol(c->lib, "OSMesaMakeCurrent", &c->make_current, sizeof c->make_current) ||
        !symbol(c->lib, "OSMesaDestroyContext", &c->destroy, sizeof c->destroy) ||
        !symbol(c->lib, "OSMesaGetProcAddress", &c->get_proc, sizeof c->get_proc))
        return fr_error_set(err, FR_ERR_RENDER, "%s lacks the OSMesa functions",
                            FLATRIDE_OSMESA_LIBRARY);
    return FR_OK;
}

static fr_gl_context *osmesa_create(fr_error *err)
{
    fr_gl_context *c = calloc(1, sizeof *c);
    if (!c) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory for the GL context");
        return NULL;
    }
    if (load_library(c, err) != FR_OK) {
        free(c);
        return NULL;
    }
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    c->ctx = c->create_attribs(attribs, NULL);
    if (!c->ctx) {
        free(c);
        fr_error_set(err, FR_ERR_RENDER,
                     "cannot create an OpenGL 3.3 core context with OSMesa (libosmesa6)");
        return NULL;
    }
    if (osmesa_make_current(c, err) != FR_OK || fr_gl_api_load(lookup_gl, c, err) != FR_OK) {
        osmesa_destroy(c);
        return NULL;
    }
    return c;
}

static const fr_gl_backend osmesa_backend = {
    .name = "OSMesa",
    .create = osmesa_create,
    .make_current = osmesa_make_current,
    .destroy = osmesa_destroy,
};

const fr_gl_backend *fr_gl_backend_osmesa(void) { return &osmesa_backend; }
