/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The figure backends behind flatride/output.h: a thin layer over the renderer with the PNG
 * codec and over the cairo writer, which stay the only writers of the bytes. */
#include "flatride/output.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/datadir.h"
#include "flatride/vector.h"

struct fr_output {
    fr_output_format format;
    fr_renderer *renderer;  /* PNG: draws; SVG/PDF: lends its fontset, or NULL */
    bool own_renderer;
    fr_fontset *fonts;      /* SVG/PDF without a renderer: loaded here */
    fr_vector_writer *vector;
    fr_image_pool *images;  /* PNG: every page's image comes from here and goes back */
    char date[21];          /* SVG/PDF: SOURCE_DATE_EPOCH, the PDF's dates ("" = none) */
};

struct fr_output_page {
    fr_image_pool *pool;    /* PNG: where image goes back */
    fr_image *image;        /* PNG */
    fr_strbuf doc;          /* SVG, PDF */
    int width_px, height_px;
};

static const char *const exts[] = {"png", "svg", "pdf"};
static const char *const media[] = {"image/png", "image/svg+xml", "application/pdf"};

const char *fr_output_ext(fr_output_format format)
{
    return (unsigned)format < 3 ? exts[format] : "png";
}

const char *fr_output_media_type(fr_output_format format)
{
    return (unsigned)format < 3 ? media[format] : media[0];
}

static fr_status open_png(fr_output *o, fr_error *err)
{
    if (!o->renderer) {
        o->renderer = fr_renderer_create(NULL, err);
        if (!o->renderer)
            return err->status;
        o->own_renderer = true;
    }
    o->images = fr_image_pool_create(err);
    return o->images ? FR_OK : err->status;
}

static fr_status open_vector(fr_output *o, fr_error *err)
{
    bool has_date;
    if (fr_vector_source_date(o->date, &has_date, err) != FR_OK)
        return err->status;
    if (!has_date)
        o->date[0] = '\0';
    const fr_fontset *fs = o->renderer ? fr_renderer_fontset(o->renderer) : NULL;
    if (!fs) {
        char fonts_dir[4096];
        if (fr_data_subdir(NULL, "fonts", fonts_dir, sizeof fonts_dir, err) != FR_OK)
            return err->status;
        if (!(o->fonts = fr_fontset_load(fonts_dir, err)))
            return err->status;
        fs = o->fonts;
    }
    o->vector = fr_vector_writer_create(fs, err);
    return o->vector ? FR_OK : err->status;
}

fr_output *fr_output_open(fr_output_format format, fr_renderer *renderer, fr_error *err)
{
    if ((unsigned)format > FR_OUTPUT_PDF) {
        fr_error_set(err, FR_ERR_USAGE, "unknown figure format %d", (int)format);
        return NULL;
    }
    fr_output *o = calloc(1, sizeof *o);
    if (!o) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    o->format = format;
    o->renderer = renderer;
    fr_status st = format == FR_OUTPUT_PNG ? open_png(o, err) : open_vector(o, err);
    if (st != FR_OK) {
        fr_output_close(o);
        return NULL;
    }
    return o;
}

void fr_output_close(fr_output *o)
{
    if (!o)
        return;
    fr_image_pool_destroy(o->images);
    fr_vector_writer_destroy(o->vector);
    fr_fontset_destroy(o->fonts);
    if (o->own_renderer)
        fr_renderer_destroy(o->renderer);
    free(o);
}

fr_output_format fr_output_format_of(const fr_output *o)
{
    return o->format;
}

const fr_fontset *fr_output_fontset(const fr_output *o)
{
    return o->renderer ? fr_renderer_fontset(o->renderer) : o->fonts;
}

fr_renderer *fr_output_renderer(const fr_output *o)
{
    return o->format == FR_OUTPUT_PNG ? o->renderer : NULL;
}

fr_status fr_output_draw(fr_output *o, const fr_drawlist *dl, const fr_output_meta *meta,
                         fr_output_page **page, fr_error *err)
{
    *page = NULL;
    fr_output_page *p = calloc(1, sizeof *p);
    if (!p)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    fr_status st;
    if (o->format == FR_OUTPUT_PNG) {
        p->pool = o->images;
        p->image = fr_image_pool_take(o->images, err);
        st = p->image ? fr_renderer_draw(o->renderer, dl, p->image, err) : err->status;
        if (st == FR_OK) {
            p->width_px = p->image->width_px;
            p->height_px = p->image->height_px;
        }
    } else {
        fr_vector_options vo = {.date_utc = o->date[0] ? o->date : NULL};
        if (meta) {
            vo.title = meta->title;
            vo.creator = meta->creator;
            if (meta->date_utc)
                vo.date_utc = meta->date_utc;
        }
        st = fr_vector_render(o->vector, dl,
                              o->format == FR_OUTPUT_SVG ? FR_VECTOR_SVG : FR_VECTOR_PDF, &vo,
                              &p->doc, err);
        if (st == FR_OK && p->doc.failed)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        p->width_px = fr_drawlist_width(dl);
        p->height_px = fr_drawlist_height(dl);
    }
    if (st != FR_OK) {
        fr_output_page_free(p);
        return st;
    }
    *page = p;
    return FR_OK;
}

fr_status fr_output_page_encode(const fr_output_page *p, uint8_t **bytes, size_t *n_bytes,
                                fr_error *err)
{
    *bytes = NULL;
    *n_bytes = 0;
    if (p->image)
        return fr_png_encode(p->image, bytes, n_bytes, err);
    uint8_t *copy = malloc(p->doc.len + 1);
    if (!copy)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (p->doc.len)
        memcpy(copy, p->doc.data, p->doc.len);
    *bytes = copy;
    *n_bytes = p->doc.len;
    return FR_OK;
}

int fr_output_page_width_px(const fr_output_page *p)
{
    return p->width_px;
}

int fr_output_page_height_px(const fr_output_page *p)
{
    return p->height_px;
}

const fr_image *fr_output_page_image(const fr_output_page *p)
{
    return p->image;
}

void fr_output_page_free(fr_output_page *p)
{
    if (!p)
        return;
    fr_image_pool_give(p->pool, p->image);
    fr_strbuf_free(&p->doc);
    free(p);
}
