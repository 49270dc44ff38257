/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/vector.h - draws a display list (draw.h) as SVG or PDF through cairo: the same
 * chart as the PNG of the OSMesa renderer (render.h), from the same commands, with lines as
 * vector paths and text as text in the same DejaVu faces.
 *
 * The display list must have been laid out with the fontset given here (the renderer's, or
 * one loaded from the same fonts directory): text is placed glyph by glyph at the positions
 * fr_text_shape gives, so labels sit exactly where the PNG has them. The glyph outlines are
 * the font's own, unhinted (hinting is for pixels). In PDF the faces are embedded as subsets
 * (TrueType) and the text is extractable (pdftotext); in SVG cairo writes each glyph used once
 * as a <symbol> outline and places it with <use>, so the file needs no font on the viewer's
 * side.
 *
 * Sizes: one display-list pixel is one SVG px (CSS px); in PDF it is 0.75 pt (1/96 in), so
 * an 800 x 500 px figure is an 8.33 x 5.21 in page and looks the same size as the PNG in a
 * browser at 100%.
 *
 * Drawing follows render.h: strokes with round joins and butt ends (pixel-snapped strokes
 * are moved onto pixel centres and get square ends, as in the PNG), dashes continuing along
 * the polyline, NaN/inf points breaking it, segments clipped to a generous box around the
 * visible area (so far-away coordinates cannot overflow cairo's fixed-point coordinates; a
 * dash pattern on such a segment may shift its phase); even-odd fills; text rotated by 90
 * degrees exactly. Lines thinner than 1 px stay thin (the PNG widens them to 1 px and fades
 * them).
 *
 * Determinism: the same display list gives the same bytes. SVG ids are cairo's sequential
 * ones; the PDF carries no creation date unless opts->date_utc gives one (see
 * fr_vector_source_date for SOURCE_DATE_EPOCH), and cairo writes no document id.
 *
 * A writer is not thread-safe; make one per thread (they are cheap: two FreeType faces).
 */
#ifndef FLATRIDE_VECTOR_H
#define FLATRIDE_VECTOR_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/draw.h"
#include "flatride/status.h"
#include "flatride/strbuf.h"
#include "flatride/text.h"

typedef enum fr_vector_format { FR_VECTOR_SVG, FR_VECTOR_PDF } fr_vector_format;

typedef struct fr_vector_writer fr_vector_writer;

/* A writer drawing text with the faces of fs (their files are opened again here: cairo sets
 * sizes on the faces it uses, which must not disturb fs's measuring). fs must outlive the
 * writer. Returns NULL and sets err when a face cannot be opened. The caller owns the result
 * (fr_vector_writer_destroy). */
fr_vector_writer *fr_vector_writer_create(const fr_fontset *fs, fr_error *err);
void fr_vector_writer_destroy(fr_vector_writer *w); /* NULL is a no-op */

typedef struct fr_vector_options {
    const char *title;    /* PDF Title; NULL = none */
    const char *creator;  /* PDF Creator, e.g. "flatride 1.2"; NULL = none */
    const char *date_utc; /* "YYYY-MM-DDThh:mm:ssZ" for the PDF's CreationDate and ModDate;
                             NULL = no dates (SVG never has one) */
} fr_vector_options;

/* Draw dl as one SVG document or one-page PDF, appended to out (caller-owned). opts may be
 * NULL. A failed display list or a cairo error is an error; out then holds a partial
 * document, which the caller discards. */
fr_status fr_vector_render(fr_vector_writer *w, const fr_drawlist *dl, fr_vector_format format,
                           const fr_vector_options *opts, fr_strbuf *out, fr_error *err);

/* fr_vector_render into a file, written to a temporary name and renamed into place (never
 * half a file). */
fr_status fr_vector_write(fr_vector_writer *w, const fr_drawlist *dl, fr_vector_format format,
                          const fr_vector_options *opts, const char *path, fr_error *err);

/* SOURCE_DATE_EPOCH as "YYYY-MM-DDThh:mm:ssZ" into buf when set (*has = true); unset or
 * empty: *has = false. A value that is not a non-negative integer of seconds up to the year
 * 9999 is FR_ERR_INPUT. */
fr_status fr_vector_source_date(char buf[21], bool *has, fr_error *err);

#endif
