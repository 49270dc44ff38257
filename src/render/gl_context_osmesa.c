/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The OSMesa context: the only file that knows about OSMesa (see gl_backend.h). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <stdlib.h>

#include "gl_backend.h"

/* OSMesa needs a client colour buffer to make a context current; the renderer never draws
 * into it (it uses its own FBO), so a tiny one is enough. */
enum { DUMMY_SIDE_PX = 4 };

struct fr_gl_context {
    OSMesaContext ctx;
    unsigned char dummy[DUMMY_SIDE_PX * DUMMY_SIDE_PX * 4];
};

static fr_status osmesa_make_current(fr_gl_context *c, fr_error *err)
{
    if (!OSMesaMakeCurrent(c->ctx, c->dummy, GL_UNSIGNED_BYTE, DUMMY_SIDE_PX, DUMMY_SIDE_PX))
        return fr_error_set(err, FR_ERR_RENDER, "OSMesaMakeCurrent failed");
    return FR_OK;
}

static void osmesa_destroy(fr_gl_context *c)
{
    if (!c)
        return;
    if (c->ctx) {
        /* release the current binding first so that OSMesa can free its framebuffer */
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c->ctx);
    }
    free(c);
}

static fr_gl_context *osmesa_create(fr_error *err)
{
    fr_gl_context *c = calloc(1, sizeof *c);
    if (!c) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory for the GL context");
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
    c->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c->ctx) {
        free(c);
        fr_error_set(err, FR_ERR_RENDER,
                     "cannot create an OpenGL 3.3 core context with OSMesa (libosmesa6)");
        return NULL;
    }
    if (osmesa_make_current(c, err) != FR_OK) {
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
