/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private to src/render: the off-screen GL context behind a table of functions, so that the
 * OSMesa implementation (gl_context_osmesa.c, the only file that includes osmesa.h) can be
 * replaced by another one (EGL surfaceless) without touching the renderer.
 *
 * The context is OpenGL 3.3 core; the renderer draws only into its own framebuffer objects.
 */
#ifndef FLATRIDE_GL_BACKEND_H
#define FLATRIDE_GL_BACKEND_H

#include "flatride/status.h"

typedef struct fr_gl_context fr_gl_context;

typedef struct fr_gl_backend {
    const char *name; /* "OSMesa" */
    /* Create a context and make it current. Returns NULL and sets err on failure. */
    fr_gl_context *(*create)(fr_error *err);
    /* Make the context current again (before drawing). */
    fr_status (*make_current)(fr_gl_context *ctx, fr_error *err);
    void (*destroy)(fr_gl_context *ctx); /* NULL is a no-op */
} fr_gl_backend;

const fr_gl_backend *fr_gl_backend_osmesa(void);

#endif
