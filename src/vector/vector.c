/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SVG and PDF documents from a display list: cairo surfaces written into memory, then to a
 * file atomically. */
#define _GNU_SOURCE /* memmem */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include "flatride/fileio.h"
#include "vector_internal.h"

/* One display-list pixel in PDF points: a CSS px is 1/96 in, a point 1/72 in. */
static const double PDF_PT_PER_PX = 72.0 / 96.0;

fr_vector_writer *fr_vector_writer_create(const fr_fontset *fs, fr_error *err)
{
    if (!fs) {
        fr_error_set(err, FR_ERR_USAGE, "vector: no fontset");
        return NULL;
    }
    fr_vector_writer *w = calloc(1, sizeof *w);
    if (!w) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    w->fonts = fs;
    if (fr_vector_faces_open(w, err) != FR_OK) {
        fr_vector_writer_destroy(w);
        return NULL;
    }
    return w;
}

void fr_vector_writer_destroy(fr_vector_writer *w)
{
    if (!w)
        return;
    fr_vector_faces_close(w);
    free(w->shaped);
    free(w->glyphs);
    free(w->clusters);
    free(w->pts);
    free(w);
}

static cairo_status_t append_to_strbuf(void *closure, const unsigned char *data,
                                       unsigned int length)
{
    fr_strbuf *sb = closure;
    fr_strbuf_append_n(sb, (const char *)data, length);
    return sb->failed ? CAIRO_STATUS_NO_MEMORY : CAIRO_STATUS_SUCCESS;
}

static fr_status surface_error(cairo_surface_t *s, fr_error *err)
{
    cairo_status_t cs = cairo_surface_status(s);
    if (cs == CAIRO_STATUS_SUCCESS)
        return FR_OK;
    return fr_error_set(err, cs == CAIRO_STATUS_NO_MEMORY ? FR_ERR_NOMEM : FR_ERR_RENDER,
                        "cairo: %s", cairo_status_to_string(cs));
}

/* cairo numbers SVG surface ids ("surface17") from a counter shared by every surface of the
 * process, so the second figure of a batch would differ from the same figure drawn alone.
 * Renumber them 1, 2, ... in order of first appearance (the other ids - glyph, clip - are
 * counted per document already). */
static fr_status renumber_surface_ids(fr_strbuf *out, size_t start, fr_error *err)
{
    enum { MAX_IDS = 64 };
    static const char tag[] = "surface";
    const size_t tag_len = sizeof tag - 1;
    unsigned long seen[MAX_IDS];
    int n_seen = 0;
    fr_strbuf sb = {0};
    const char *p = out->data + start, *end = out->data + out->len;
    while (p < end) {
        const char *hit = memmem(p, (size_t)(end - p), tag, tag_len);
        const char *digits = hit ? hit + tag_len : end;
        if (!hit || digits >= end || *digits < '0' || *digits > '9') {
            const char *stop = hit ? digits : end;
            fr_strbuf_append_n(&sb, p, (size_t)(stop - p));
            p = stop;
            continue;
        }
        char *after;
        unsigned long id = strtoul(digits, &after, 10);
        int k = 0;
        while (k < n_seen && seen[k] != id)
            k++;
        if (k == n_seen) {
            if (n_seen == MAX_IDS) {
                fr_strbuf_free(&sb);
                return fr_error_set(err, FR_ERR_LIMIT, "vector: more than %d SVG surfaces",
                                    MAX_IDS);
            }
            seen[n_seen++] = id;
        }
        fr_strbuf_append_n(&sb, p, (size_t)(digits - p));
        fr_strbuf_appendf(&sb, "%d", k + 1);
        p = after;
    }
    if (sb.failed) {
        fr_strbuf_free(&sb);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    out->len = start;
    fr_strbuf_append_n(out, sb.data, sb.len);
    fr_strbuf_free(&sb);
    return out->failed ? fr_error_set(err, FR_ERR_NOMEM, "out of memory") : FR_OK;
}

fr_status fr_vector_render(fr_vector_writer *w, const fr_drawlist *dl, fr_vector_format format,
                           const fr_vector_options *opts, fr_strbuf *out, fr_error *err)
{
    if (fr_drawlist_status(dl, err) != FR_OK)
        return err->status;
    const fr_vector_options none = {0};
    if (!opts)
        opts = &none;
    double width = fr_drawlist_width(dl), height = fr_drawlist_height(dl);
    size_t start = out->len;
    cairo_surface_t *s;
    double scale = 1.0;
    if (format == FR_VECTOR_SVG) {
        s = cairo_svg_surface_create_for_stream(append_to_strbuf, out, width, height);
        cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
        cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
    } else if (format == FR_VECTOR_PDF) {
        scale = PDF_PT_PER_PX;
        s = cairo_pdf_surface_create_for_stream(append_to_strbuf, out, width * scale,
                                                height * scale);
        /* cairo stamps the current time unless told otherwise; "" means no date at all. */
        const char *date = opts->date_utc ? opts->date_utc : "";
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, date);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_MOD_DATE, date);
        if (opts->title)
            cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, opts->title);
        if (opts->creator)
            cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, opts->creator);
    } else {
        return fr_error_set(err, FR_ERR_USAGE, "vector: unknown format %d", (int)format);
    }
    if (surface_error(s, err) != FR_OK) {
        cairo_surface_destroy(s);
        return err->status;
    }
    cairo_t *cr = cairo_create(s);
    cairo_scale(cr, scale, scale);
    fr_status st = fr_vector_draw_list(w, cr, dl, err);
    cairo_destroy(cr);
    cairo_surface_finish(s); /* writes the document (fonts, trailer) through the stream */
    if (st == FR_OK)
        st = surface_error(s, err);
    cairo_surface_destroy(s);
    if (st == FR_OK && out->failed)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (st == FR_OK && format == FR_VECTOR_SVG)
        st = renumber_surface_ids(out, start, err);
    return st;
}

fr_status fr_vector_write(fr_vector_writer *w, const fr_drawlist *dl, fr_vector_format format,
                          const fr_vector_options *opts, const char *path, fr_error *err)
{
    fr_strbuf sb = {0};
    fr_status st = fr_vector_render(w, dl, format, opts, &sb, err);
    if (st == FR_OK)
        st = fr_file_write_atomic(path, sb.data, sb.len, err);
    fr_strbuf_free(&sb);
    return st;
}

fr_status fr_vector_source_date(char buf[21], bool *has, fr_error *err)
{
    *has = false;
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    if (!sde || !*sde)
        return FR_OK;
    for (const char *p = sde; *p; p++)
        if (*p < '0' || *p > '9')
            return fr_error_set(err, FR_ERR_INPUT,
                                "SOURCE_DATE_EPOCH='%s' is not a number of seconds", sde);
    errno = 0;
    unsigned long long v = strtoull(sde, NULL, 10);
    if (errno || v > 253402300799ULL) /* 9999-12-31T23:59:59Z */
        return fr_error_set(err, FR_ERR_INPUT, "SOURCE_DATE_EPOCH='%s' is out of range", sde);
    time_t t = (time_t)v;
    struct tm tm;
    if (!gmtime_r(&t, &tm) || strftime(buf, 21, "%Y-%m-%dT%H:%M:%SZ", &tm) != 20)
        return fr_error_set(err, FR_ERR_INPUT, "cannot format SOURCE_DATE_EPOCH='%s'", sde);
    *has = true;
    return FR_OK;
}
