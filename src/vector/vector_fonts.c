/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The fontset's faces through cairo-ft, opened from the same (verified) font files. */
#include <stdlib.h>

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include "vector_internal.h"

/* cairo keeps font faces alive in its caches after the writer lets go of them (scaled-font
 * holdovers), so a face's FT_Face - and the FT_Library it belongs to - must live until cairo
 * finalises that face. Each face holds a reference on this record; the last one out closes
 * the library. */
typedef struct ft_library_ref {
    FT_Library library;
    int refs;
} ft_library_ref;

typedef struct face_ref {
    FT_Face face;
    ft_library_ref *lib;
} face_ref;

static void library_release(ft_library_ref *lib)
{
    if (--lib->refs == 0) {
        FT_Done_FreeType(lib->library);
        free(lib);
    }
}

static void face_finalised(void *p)
{
    face_ref *f = p;
    FT_Done_Face(f->face);
    library_release(f->lib);
    free(f);
}

static const cairo_user_data_key_t face_key;

fr_status fr_vector_faces_open(fr_vector_writer *w, fr_error *err)
{
    ft_library_ref *lib = calloc(1, sizeof *lib);
    if (!lib)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory opening fonts");
    if (FT_Init_FreeType(&lib->library)) {
        free(lib);
        return fr_error_set(err, FR_ERR_RENDER, "FreeType initialisation failed");
    }
    lib->refs = 1; /* this function's own, dropped at the end */
    fr_status st = FR_OK;
    for (int s = 0; s < FR_FONT_STYLE_COUNT && st == FR_OK; s++) {
        const char *path = fr_fontset_file(w->fonts, (fr_font_style)s);
        face_ref *f = calloc(1, sizeof *f);
        if (!f) {
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory opening fonts");
            break;
        }
        FT_Error fe = FT_New_Face(lib->library, path, 0, &f->face);
        if (fe) {
            free(f);
            st = fr_error_set(err, FR_ERR_INPUT, "FreeType cannot open %s (error %d)", path, fe);
            break;
        }
        f->lib = lib;
        lib->refs++;
        /* Outlines as designed: hinting is for pixels, positions come from fr_text_shape. */
        cairo_font_face_t *cf = cairo_ft_font_face_create_for_ft_face(f->face, FT_LOAD_NO_HINTING);
        if (cairo_font_face_status(cf) != CAIRO_STATUS_SUCCESS ||
            cairo_font_face_set_user_data(cf, &face_key, f, face_finalised) !=
                CAIRO_STATUS_SUCCESS) {
            cairo_font_face_destroy(cf);
            face_finalised(f);
            st = fr_error_set(err, FR_ERR_RENDER, "cairo cannot use the font %s", path);
            break;
        }
        w->faces[s] = cf;
    }
    library_release(lib);
    return st;
}

void fr_vector_faces_close(fr_vector_writer *w)
{
    for (int s = 0; s < FR_FONT_STYLE_COUNT; s++) {
        cairo_font_face_destroy(w->faces[s]); /* NULL is a no-op */
        w->faces[s] = NULL;
    }
}
