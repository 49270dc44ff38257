/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/output.h - one interface to the figure backends: a laid-out display list
 * (draw.h) becomes the bytes of a PNG (OSMesa renderer, render.h, then libpng, image.h) or
 * of an SVG or PDF document (cairo, vector.h). A command opens the backend its format names
 * once, lays its figures out with the backend's fontset, draws each into a page and encodes
 * the page; it never asks which backend it has.
 *
 * open: PNG draws with the renderer given (borrowed) or one of its own; SVG and PDF draw
 *       with cairo and the renderer's fontset, or (no renderer) the fonts of the data
 *       directory, and need no GL; they read SOURCE_DATE_EPOCH here (a malformed one is
 *       FR_ERR_INPUT), the only date a PDF carries.
 * draw: on the thread that opened the backend (the GL context is not thread-safe); the page
 *       holds the pixels (PNG) or the finished document (SVG, PDF).
 * encode, free: on any thread, so that a writer thread deflates a PNG while the next figure
 *       is drawn. A PNG page's image comes from the backend's pool and goes back to it:
 *       free every page before closing the backend.
 * The bytes are those of the writers themselves: fr_png_encode, fr_vector_render.
 */
#ifndef FLATRIDE_OUTPUT_H
#define FLATRIDE_OUTPUT_H

#include <stddef.h>
#include <stdint.h>

#include "flatride/draw.h"
#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride/status.h"
#include "flatride/text.h"

typedef enum fr_output_format { FR_OUTPUT_PNG, FR_OUTPUT_SVG, FR_OUTPUT_PDF } fr_output_format;

/* "png", "svg", "pdf": the file extension (no dot). */
const char *fr_output_ext(fr_output_format format);
/* "image/png", "image/svg+xml", "application/pdf". */
const char *fr_output_media_type(fr_output_format format);

typedef struct fr_output fr_output;
typedef struct fr_output_page fr_output_page;

/* The document's metadata (PDF only; SVG and PNG carry none). */
typedef struct fr_output_meta {
    const char *title;    /* NULL = none */
    const char *creator;  /* NULL = none */
    const char *date_utc; /* "YYYY-MM-DDThh:mm:ssZ"; NULL = SOURCE_DATE_EPOCH's, else none */
} fr_output_meta;

/* Open the backend of format. renderer (may be NULL) is borrowed and must outlive the
 * backend. NULL and err on failure (no GL context, fonts missing). */
fr_output *fr_output_open(fr_output_format format, fr_renderer *renderer, fr_error *err);
/* Frees the backend (and a renderer it made); NULL is a no-op. */
void fr_output_close(fr_output *o);

fr_output_format fr_output_format_of(const fr_output *o);
/* The fonts to lay figures out with (text is measured as the backend draws it). */
const fr_fontset *fr_output_fontset(const fr_output *o);
/* The PNG backend's renderer (NULL for SVG and PDF), for what only pixels can do. */
fr_renderer *fr_output_renderer(const fr_output *o);

/* Draw dl into a new page (*page, caller frees). meta may be NULL. */
fr_status fr_output_draw(fr_output *o, const fr_drawlist *dl, const fr_output_meta *meta,
                         fr_output_page **page, fr_error *err);
/* The page's bytes: *bytes malloc'ed (caller frees), *n_bytes long. Any thread. */
fr_status fr_output_page_encode(const fr_output_page *p, uint8_t **bytes, size_t *n_bytes,
                                fr_error *err);
/* The figure's size in pixels (SVG px; a PDF page is 0.75 pt a pixel). */
int fr_output_page_width_px(const fr_output_page *p);
int fr_output_page_height_px(const fr_output_page *p);
/* A PNG page's pixels (owned by the page), NULL for SVG and PDF. */
const fr_image *fr_output_page_image(const fr_output_page *p);
/* Any thread; NULL is a no-op. */
void fr_output_page_free(fr_output_page *p);

#endif
