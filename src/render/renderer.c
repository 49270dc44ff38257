/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atlas.h"
#include "build.h"
#include "flatride/clock.h"
#include "flatride/datadir.h"
#include "flatride/render.h"
#include "gl_api.h"
#include "gl_backend.h"
#include "program_cache.h"
#include "shaders.h"

typedef struct program {
    GLuint id;
    GLint u_size, u_inside, u_atlas;
} program;

/* One small program per kind of geometry (shaders.h says why). */
typedef enum prog_id {
    PROG_STROKE, /* stroke segments */
    PROG_SHAPE,  /* glyph quads, rectangles and convex fills */
    PROG_FRINGE, /* polygon edge fringes */
    PROG_SOLID,  /* colour only: composites and stencil passes (large areas) */
    PROG_COUNT
} prog_id;

static const struct {
    const char *source, *name;
} prog_sources[PROG_COUNT] = {
    [PROG_STROKE] = {fr_shader_stroke, "stroke"}, [PROG_SHAPE] = {fr_shader_shape, "shape"},
    [PROG_FRINGE] = {fr_shader_fringe, "fringe"},
    [PROG_SOLID] = {fr_shader_solid, "solid"},
};

struct fr_renderer {
    const fr_gl_backend *backend;
    fr_gl_context *ctx;
    fr_fontset *fonts;
    program prog[PROG_COUNT];
    GLuint vao, vbo;
    size_t vbo_bytes;
    GLuint fbo, rb_color, rb_stencil;
    int fbo_w, fbo_h;
    bool has_stencil;   /* stencil attached */
    bool stencil_dirty; /* must be cleared before the next polygon */
    GLint max_side_px;
    GLuint atlas_tex;
    int atlas_tex_h;
    fr_atlas atlas;
    rbuild build;
    fr_render_timing timing;
    char fingerprint[1024];
};

static const char *gl_error_name(GLenum e)
{
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
    }
}

/* Any pending GL error becomes an fr_error naming the step. */
static fr_status check_gl(const char *what, fr_error *err)
{
    GLenum e = glGetError(), first = e;
    while (e != GL_NO_ERROR)
        e = glGetError();
    if (first != GL_NO_ERROR)
        return fr_error_set(err, FR_ERR_RENDER, "OpenGL error %s (0x%x) during %s",
                            gl_error_name(first), first, what);
    return FR_OK;
}

static GLuint compile(GLenum type, const char *src, const char *name, fr_error *err)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        for (char *c = log; *c; c++)
            if (*c == '\n')
                *c = ' ';
        fr_error_set(err, FR_ERR_RENDER, "shader %s does not compile: %s", name, log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

/* The vertex shader is shared by all programs and compiled only when a program is not in
 * the program cache (*vs is 0 until then). */
static fr_status make_program(program *p, const fr_program_cache *cache, const char *frag_src,
                              const char *name, GLuint *vs, fr_error *err)
{
    const char *sources[] = {fr_shader_vertex, frag_src, "o_color"};
    char key[65];
    fr_program_cache_key(cache, sources, 3, key);
    p->id = glCreateProgram();
    if (!fr_program_cache_load(cache, key, p->id)) {
        if (!*vs && !(*vs = compile(GL_VERTEX_SHADER, fr_shader_vertex, "vertex", err)))
            return FR_ERR_RENDER;
        GLuint fs = compile(GL_FRAGMENT_SHADER, frag_src, name, err);
        if (!fs)
            return FR_ERR_RENDER;
        glAttachShader(p->id, *vs);
        glAttachShader(p->id, fs);
        glBindFragDataLocation(p->id, 0, "o_color");
        if (cache->enabled)
            glProgramParameteri(p->id, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
        glLinkProgram(p->id);
        glDeleteShader(fs);
        GLint ok = 0;
        glGetProgramiv(p->id, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[512] = "";
            glGetProgramInfoLog(p->id, sizeof log, NULL, log);
            return fr_error_set(err, FR_ERR_RENDER, "program %s does not link: %s", name, log);
        }
        fr_program_cache_store(cache, key, p->id);
    }
    p->u_size = glGetUniformLocation(p->id, "u_size");
    p->u_inside = glGetUniformLocation(p->id, "u_inside");
    p->u_atlas = glGetUniformLocation(p->id, "u_atlas");
    return FR_OK;
}

static fr_status setup_gl(fr_renderer *r, fr_error *err)
{
    fr_program_cache cache;
    fr_program_cache_init(&cache);
    GLuint vs = 0;
    fr_status st = FR_OK;
    for (int i = 0; i < PROG_COUNT && st == FR_OK; i++)
        st = make_program(&r->prog[i], &cache, prog_sources[i].source, prog_sources[i].name, &vs,
                          err);
    if (vs)
        glDeleteShader(vs);
    if (st != FR_OK)
        return st;

    glGenVertexArrays(1, &r->vao);
    glBindVertexArray(r->vao);
    glGenBuffers(1, &r->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glEnableVertexAttribArray(3);
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(rvertex),
                          (const void *)offsetof(rvertex, x));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(rvertex),
                          (const void *)offsetof(rvertex, p));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(rvertex),
                          (const void *)offsetof(rvertex, q));
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(rvertex),
                          (const void *)offsetof(rvertex, rgba));
    glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, sizeof(rvertex),
                          (const void *)offsetof(rvertex, mode));

    glGenTextures(1, &r->atlas_tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->atlas_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    GLint rb_max = 0, vp_max[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb_max);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp_max);
    r->max_side_px = rb_max;
    if (vp_max[0] < r->max_side_px)
        r->max_side_px = vp_max[0];
    if (vp_max[1] < r->max_side_px)
        r->max_side_px = vp_max[1];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    return check_gl("renderer set-up", err);
}

/* The CPU architecture the rasteriser runs on (llvmpipe's code generator targets it). */
static const char *arch_name(void)
{
#if defined(__x86_64__)
    return "x86_64";
#elif defined(__aarch64__)
    return "aarch64";
#elif defined(__i386__)
    return "i386";
#elif defined(__powerpc64__)
    return "ppc64";
#elif defined(__riscv)
    return "riscv";
#else
    return "other";
#endif
}

/* What decides the pixels: backend and driver with its LLVM version, GL and Mesa versions,
 * the architecture, FreeType with its pinned hinting settings and the font hashes. Not
 * libpng (pixels are hashed decoded) and not llvmpipe's vector width ("256 bits"), which
 * changes no pixel. */
static void make_fingerprint(fr_renderer *r)
{
    char driver[256];
    snprintf(driver, sizeof driver, "%s", (const char *)glGetString(GL_RENDERER));
    char *bits = strstr(driver, " bits)");
    if (bits) {
        char *comma = bits;
        while (comma > driver && *comma != ',')
            comma--;
        if (*comma == ',')
            memmove(comma, bits + 5, strlen(bits + 5) + 1); /* keep the ')' */
    }
    snprintf(r->fingerprint, sizeof r->fingerprint, "%s %s; OpenGL %s; %s; %s; fonts %s",
             r->backend->name, driver, (const char *)glGetString(GL_VERSION), arch_name(),
             fr_fontset_freetype_version(r->fonts), fr_fontset_fingerprint(r->fonts));
}

fr_renderer *fr_renderer_create(const fr_renderer_options *opts, fr_error *err)
{
    double t0 = fr_clock_ms();
    fr_renderer *r = calloc(1, sizeof *r);
    if (!r) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory for the renderer");
        return NULL;
    }
    char fonts_dir[4096];
    if (fr_data_subdir(opts ? opts->fonts_dir : NULL, "fonts", fonts_dir, sizeof fonts_dir,
                       err) != FR_OK) {
        free(r);
        return NULL;
    }
    r->fonts = fr_fontset_load(fonts_dir, err);
    if (!r->fonts || fr_atlas_init(&r->atlas, err) != FR_OK) {
        fr_renderer_destroy(r);
        return NULL;
    }
    r->backend = fr_gl_backend_osmesa();
    r->ctx = r->backend->create(err);
    if (!r->ctx || setup_gl(r, err) != FR_OK) {
        fr_renderer_destroy(r);
        return NULL;
    }
    make_fingerprint(r);
    r->timing.setup_ms = fr_clock_ms() - t0;
    return r;
}

void fr_renderer_destroy(fr_renderer *r)
{
    if (!r)
        return;
    if (r->ctx && r->backend->make_current(r->ctx, NULL) == FR_OK) {
        for (int i = 0; i < PROG_COUNT; i++)
            if (r->prog[i].id)
                glDeleteProgram(r->prog[i].id);
        glDeleteBuffers(1, &r->vbo);
        glDeleteVertexArrays(1, &r->vao);
        glDeleteTextures(1, &r->atlas_tex);
        glDeleteFramebuffers(1, &r->fbo);
        glDeleteRenderbuffers(1, &r->rb_color);
        glDeleteRenderbuffers(1, &r->rb_stencil);
    }
    if (r->backend)
        r->backend->destroy(r->ctx);
    fr_fontset_destroy(r->fonts);
    fr_atlas_free(&r->atlas);
    rbuild_free(&r->build);
    free(r);
}

const fr_fontset *fr_renderer_fontset(const fr_renderer *r) { return r->fonts; }
const char *fr_renderer_fingerprint(const fr_renderer *r) { return r->fingerprint; }
fr_render_timing fr_renderer_timing(const fr_renderer *r) { return r->timing; }

/* The framebuffer only grows, so a run of figures allocates it once. The stencil buffer
 * (even-odd polygons only) is attached the first time a figure needs it: most charts never
 * do, and every megabyte first touched costs time on this kind of machine. It is cleared
 * once when allocated; every polygon resets the stencil it set, so it stays zero. */
static fr_status ensure_fbo(fr_renderer *r, int w, int h, bool need_stencil, fr_error *err)
{
    bool grow = !r->fbo || w > r->fbo_w || h > r->fbo_h;
    bool add_stencil = need_stencil && (grow || !r->has_stencil);
    if (!grow && !add_stencil)
        return FR_OK;
    int nw = w > r->fbo_w ? w : r->fbo_w, nh = h > r->fbo_h ? h : r->fbo_h;
    if (!r->fbo) {
        glGenFramebuffers(1, &r->fbo);
        glGenRenderbuffers(1, &r->rb_color);
        glGenRenderbuffers(1, &r->rb_stencil);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    if (grow) {
        glBindRenderbuffer(GL_RENDERBUFFER, r->rb_color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, nw, nh);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  r->rb_color);
    }
    if (add_stencil || (grow && r->has_stencil)) {
        /* Stencil only (1 byte a pixel: 1.6 MB at 1600x1000 against 6.4 MB with depth);
         * nothing here tests depth. */
        glBindRenderbuffer(GL_RENDERBUFFER, r->rb_stencil);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_STENCIL_INDEX8, nw, nh);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  r->rb_stencil);
        r->has_stencil = true;
        r->stencil_dirty = true;
    }
    GLenum fs = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    fr_status st = check_gl("framebuffer allocation", err);
    if (st != FR_OK)
        return st;
    if (fs != GL_FRAMEBUFFER_COMPLETE)
        return fr_error_set(err, FR_ERR_RENDER, "framebuffer %dx%d incomplete (status 0x%x)",
                            nw, nh, fs);
    r->fbo_w = nw;
    r->fbo_h = nh;
    return FR_OK;
}

static fr_status upload_atlas(fr_renderer *r, fr_error *err)
{
    fr_atlas *a = &r->atlas;
    glBindTexture(GL_TEXTURE_2D, r->atlas_tex);
    if (a->resized || r->atlas_tex_h != a->height_px) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, a->width_px, a->height_px, 0, GL_RED,
                     GL_UNSIGNED_BYTE, a->pixels);
        r->atlas_tex_h = a->height_px;
        a->resized = false;
    } else if (a->dirty_y0 < a->dirty_y1) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, a->dirty_y0, a->width_px, a->dirty_y1 - a->dirty_y0,
                        GL_RED, GL_UNSIGNED_BYTE,
                        a->pixels + (size_t)a->dirty_y0 * (size_t)a->width_px);
    }
    a->dirty_y0 = a->dirty_y1 = 0;
    return check_gl("glyph atlas upload", err);
}

static fr_status build_all(fr_renderer *r, const fr_drawlist *dl, fr_error *err)
{
    int w = fr_drawlist_width(dl), h = fr_drawlist_height(dl);
    size_t n = fr_drawlist_count(dl);
    for (int attempt = 0; attempt < 2; attempt++) {
        rbuild_reset(&r->build);
        fr_status st = FR_OK;
        for (size_t i = 0; i < n && st == FR_OK; i++) {
            fr_draw_cmd c = fr_drawlist_get(dl, i);
            st = rbuild_command(&r->build, &c, w, h, r->fonts, &r->atlas, err);
        }
        if (st == FR_OK)
            rbuild_merge(&r->build);
        if (st != FR_ERR_LIMIT || (err && err->status != FR_OK))
            return st;
        /* The atlas is full of other figures' glyphs: start it afresh, once. */
        fr_atlas_clear(&r->atlas);
    }
    return fr_error_set(err, FR_ERR_LIMIT, "render: the glyphs of one figure do not fit into "
                                           "a %dx%d atlas", FR_ATLAS_WIDTH_PX,
                        FR_ATLAS_MAX_HEIGHT_PX);
}

/* Ordinary "over" blending of the colour; alpha (the coverage scratch) is left at 0. */
static void blend_over(void)
{
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

/* Composite the colour by the coverage held in the image's alpha, and reset alpha to 0 so
 * that every pixel is composited once however many primitives overlap it. */
static void blend_composite(void)
{
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_ZERO, GL_ZERO);
}

static void blend_alpha(GLenum equation)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendEquationSeparate(GL_FUNC_ADD, equation);
}

/* The image's alpha channel is scratch space for coverage: 0 between operations. */
static void execute(fr_renderer *r, int w, int h)
{
    const rbuild *b = &r->build;
    for (int i = 0; i < PROG_COUNT; i++) {
        glUseProgram(r->prog[i].id);
        glUniform2f(r->prog[i].u_size, (float)w, (float)h);
        if (r->prog[i].u_atlas >= 0)
            glUniform1i(r->prog[i].u_atlas, 0);
    }
    const program *cur = &r->prog[PROG_COUNT - 1]; /* the one in use after the loop */
#define USE(k)                           \
    do {                                 \
        if (cur != &r->prog[k]) {        \
            cur = &r->prog[k];           \
            glUseProgram(cur->id);       \
        }                                \
    } while (0)
    bool over = false;
    for (size_t i = 0; i < b->n_ops; i++) {
        const rop *o = &b->ops[i];
        glScissor(o->sx, o->sy, o->sw, o->sh);
        GLint first = (GLint)o->first;
        GLsizei count = (GLsizei)o->count;
        switch (o->kind) {
        case ROP_STROKE_DIRECT:
        case ROP_RECT:
        case ROP_TEXT:
            /* Blend state changes cost llvmpipe ~0.15 ms each: set only when different. */
            USE(o->kind == ROP_STROKE_DIRECT ? PROG_STROKE : PROG_SHAPE);
            if (!over) {
                blend_over();
                over = true;
            }
            glDrawArrays(GL_TRIANGLES, first, count);
            break;
        case ROP_STROKE_MAX:
            USE(PROG_STROKE);
            blend_alpha(GL_MAX);
            glDrawArrays(GL_TRIANGLES, first, count);
            USE(PROG_SOLID);
            blend_composite();
            glDrawArrays(GL_TRIANGLES, (GLint)o->first3, (GLsizei)o->count3);
            over = false;
            break;
        case ROP_POLYGON: {
            over = false;
            glEnable(GL_STENCIL_TEST);
            glStencilMask(1);
            /* 1: parity of the fan at each pixel centre = even-odd inside */
            USE(PROG_SOLID);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glStencilFunc(GL_ALWAYS, 0, 1);
            glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
            glDrawArrays(GL_TRIANGLES, first, count);
            /* 2: inside gets full coverage */
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
            glStencilFunc(GL_EQUAL, 1, 1);
            blend_alpha(GL_MAX);
            glDrawArrays(GL_TRIANGLES, (GLint)o->first3, (GLsizei)o->count3);
            /* 3, 4: near an edge, coverage from the distance to the nearest edge */
            const program *f = &r->prog[PROG_FRINGE];
            USE(PROG_FRINGE);
            glUniform1f(f->u_inside, 1.0f);
            blend_alpha(GL_MIN);
            glDrawArrays(GL_TRIANGLES, (GLint)o->first2, (GLsizei)o->count2);
            glUniform1f(f->u_inside, 0.0f);
            glStencilFunc(GL_EQUAL, 0, 1);
            blend_alpha(GL_MAX);
            glDrawArrays(GL_TRIANGLES, (GLint)o->first2, (GLsizei)o->count2);
            /* 5: composite once, clearing stencil and alpha */
            USE(PROG_SOLID);
            glStencilFunc(GL_ALWAYS, 0, 1);
            glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
            blend_composite();
            glDrawArrays(GL_TRIANGLES, (GLint)o->first3, (GLsizei)o->count3);
            glDisable(GL_STENCIL_TEST);
            break;
        }
        }
    }
}

fr_status fr_renderer_draw(fr_renderer *r, const fr_drawlist *dl, fr_image *out, fr_error *err)
{
    if (!r || !dl || !out)
        return fr_error_set(err, FR_ERR_USAGE, "render: renderer, display list and image needed");
    fr_status st = fr_drawlist_status(dl, err);
    if (st != FR_OK)
        return st;
    int w = fr_drawlist_width(dl), h = fr_drawlist_height(dl);
    if (w < 1 || h < 1 || w > r->max_side_px || h > r->max_side_px || w > FR_IMAGE_MAX_SIDE_PX ||
        h > FR_IMAGE_MAX_SIDE_PX || !fr_image_bytes(w, h, 4))
        return fr_error_set(err, FR_ERR_LIMIT, "render: image %dx%d px exceeds the limit %d",
                            w, h, r->max_side_px < FR_IMAGE_MAX_SIDE_PX ? r->max_side_px
                                                                          : FR_IMAGE_MAX_SIDE_PX);
    double t0 = fr_clock_ms();
    st = build_all(r, dl, err);
    if (st != FR_OK)
        return st;
    double t1 = fr_clock_ms();
    if ((st = r->backend->make_current(r->ctx, err)) != FR_OK ||
        (st = check_gl("an earlier figure", err)) != FR_OK ||
        (st = ensure_fbo(r, w, h, r->build.has_polygon, err)) != FR_OK ||
        (st = upload_atlas(r, err)) != FR_OK)
        return st;

    const rbuild *b = &r->build;
    size_t bytes = b->n_v * sizeof(rvertex);
    glBindVertexArray(r->vao);
    glBindBuffer(GL_ARRAY_BUFFER, r->vbo);
    if (bytes > r->vbo_bytes) {
        size_t cap = r->vbo_bytes ? r->vbo_bytes : 1 << 16;
        while (cap < bytes)
            cap *= 2;
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)cap, NULL, GL_STREAM_DRAW);
        r->vbo_bytes = cap;
    }
    if (bytes)
        glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)bytes, b->v);

    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    glViewport(0, 0, w, h);
    glScissor(0, 0, w, h);
    fr_rgba bg = fr_drawlist_background(dl);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 0.0f);
    GLbitfield clear = GL_COLOR_BUFFER_BIT;
    if (r->stencil_dirty && r->build.has_polygon) {
        glScissor(0, 0, r->fbo_w, r->fbo_h);
        glStencilMask(0xff);
        glClearStencil(0);
        clear |= GL_STENCIL_BUFFER_BIT;
        r->stencil_dirty = false;
    }
    glClear(clear);
    /* Until this figure is complete the stencil may hold leftovers of a failure. */
    if (r->build.has_polygon)
        r->stencil_dirty = true;
    execute(r, w, h);
    glFinish();
    if ((st = check_gl("drawing", err)) != FR_OK)
        return st;
    r->stencil_dirty = false;
    double t2 = fr_clock_ms();
    if ((st = fr_image_resize(out, w, h, err)) != FR_OK)
        return st;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, out->pixels);
    if ((st = check_gl("glReadPixels", err)) != FR_OK)
        return st;
    double t3 = fr_clock_ms();
    r->timing.build_ms = t1 - t0;
    r->timing.gl_ms = t2 - t1;
    r->timing.readback_ms = t3 - t2;
    return FR_OK;
}
