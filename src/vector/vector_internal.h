/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/vector: the writer record and the drawing of display-list commands. */
#ifndef FLATRIDE_VECTOR_INTERNAL_H
#define FLATRIDE_VECTOR_INTERNAL_H

#include <cairo.h>

#include "flatride/vector.h"

struct fr_vector_writer {
    const fr_fontset *fonts;                        /* shapes text (not owned) */
    cairo_font_face_t *faces[FR_FONT_STYLE_COUNT];  /* the same files through cairo-ft */
    fr_glyph_pos *shaped;                           /* scratch for fr_text_shape */
    cairo_glyph_t *glyphs;                          /* scratch for cairo */
    cairo_text_cluster_t *clusters;                 /* scratch: one cluster per glyph */
    size_t cap_glyphs;
    double *pts;                                    /* scratch: one stroke piece */
    size_t cap_pts;
};

/* Open the fontset's files as cairo font faces (unhinted outlines). */
fr_status fr_vector_faces_open(fr_vector_writer *w, fr_error *err);
void fr_vector_faces_close(fr_vector_writer *w);

/* Paint the background and every command of dl on cr (a fresh context, identity matrix =
 * display-list pixels). */
fr_status fr_vector_draw_list(fr_vector_writer *w, cairo_t *cr, const fr_drawlist *dl,
                              fr_error *err);

#endif
