/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/draw.h"
#include "flatride/grow.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Commands keep offsets into two arenas (points, text) so the arenas can grow by realloc. */
typedef struct stored_cmd {
    fr_draw_cmd cmd;      /* pointers unset; resolved in fr_drawlist_get */
    size_t point_offset;  /* in floats */
    size_t text_offset;   /* in bytes */
} stored_cmd;

struct fr_drawlist {
    int width_px, height_px;
    fr_rgba background;
    bool clipped;
    fr_rect_px clip;
    stored_cmd *cmds;
    size_t n_cmds, cap_cmds;
    float *points;
    size_t n_points, cap_points; /* floats */
    char *text;
    size_t n_text, cap_text;
    fr_error err;
};

fr_drawlist *fr_drawlist_create(int width_px, int height_px, fr_rgba background, fr_error *err)
{
    if (width_px < 1 || height_px < 1 || width_px > FR_IMAGE_MAX_SIDE_PX ||
        height_px > FR_IMAGE_MAX_SIDE_PX) {
        fr_error_set(err, FR_ERR_LIMIT, "image size %dx%d px is outside 1..%d per side",
                     width_px, height_px, FR_IMAGE_MAX_SIDE_PX);
        return NULL;
    }
    fr_drawlist *dl = calloc(1, sizeof *dl);
    if (!dl) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    dl->width_px = width_px;
    dl->height_px = height_px;
    background.a = 255; /* images are opaque */
    dl->background = background;
    return dl;
}

void fr_drawlist_destroy(fr_drawlist *dl)
{
    if (!dl)
        return;
    free(dl->cmds);
    free(dl->points);
    free(dl->text);
    free(dl);
}

static bool grow(fr_drawlist *dl, void **buf, size_t *cap, size_t need, size_t elem)
{
    fr_status st = fr_grow(buf, cap, need, elem, 64);
    if (st == FR_ERR_LIMIT)
        fr_error_set(&dl->err, st, "display list too large");
    else if (st != FR_OK)
        fr_error_set(&dl->err, st, "out of memory in display list");
    return st == FR_OK;
}

static stored_cmd *push(fr_drawlist *dl, fr_draw_kind kind, const float *xy, size_t n,
                        const char *text)
{
    if (dl->err.status != FR_OK)
        return NULL;
    size_t text_len = text ? strlen(text) + 1 : 0;
    if (n > ((size_t)-1) / 4 ||
        !grow(dl, (void **)&dl->cmds, &dl->cap_cmds, dl->n_cmds + 1, sizeof *dl->cmds) ||
        !grow(dl, (void **)&dl->points, &dl->cap_points, dl->n_points + 2 * n, sizeof(float)) ||
        !grow(dl, (void **)&dl->text, &dl->cap_text, dl->n_text + text_len, 1))
        return NULL;
    stored_cmd *s = &dl->cmds[dl->n_cmds++];
    memset(s, 0, sizeof *s);
    s->cmd.kind = kind;
    s->cmd.clipped = dl->clipped;
    s->cmd.clip = dl->clip;
    s->cmd.n_points = n;
    s->point_offset = dl->n_points;
    memcpy(dl->points + dl->n_points, xy, 2 * n * sizeof(float));
    dl->n_points += 2 * n;
    s->text_offset = dl->n_text;
    if (text_len) {
        memcpy(dl->text + dl->n_text, text, text_len);
        dl->n_text += text_len;
    }
    return s;
}

void fr_drawlist_clip(fr_drawlist *dl, fr_rect_px rect)
{
    dl->clipped = true;
    dl->clip = rect;
}

void fr_drawlist_clip_none(fr_drawlist *dl)
{
    dl->clipped = false;
}

void fr_drawlist_stroke(fr_drawlist *dl, const float *xy, size_t n, const fr_stroke_style *style)
{
    if (!(style->width_px > 0) || !isfinite(style->width_px) ||
        (style->n_dash != 0 && style->n_dash != 2 && style->n_dash != 4)) {
        fr_error_set(&dl->err, FR_ERR_INPUT, "stroke: bad width or dash pattern");
        return;
    }
    if (n < 2)
        return;
    stored_cmd *s = push(dl, FR_DRAW_STROKE, xy, n, NULL);
    if (s)
        s->cmd.stroke = *style;
}

void fr_drawlist_fill(fr_drawlist *dl, const float *xy, size_t n, fr_rgba color)
{
    if (n < 3)
        return;
    for (size_t i = 0; i < 2 * n; i++)
        if (!isfinite(xy[i])) {
            fr_error_set(&dl->err, FR_ERR_INPUT, "fill: non-finite polygon vertex");
            return;
        }
    stored_cmd *s = push(dl, FR_DRAW_FILL, xy, n, NULL);
    if (s)
        s->cmd.fill = color;
}

void fr_drawlist_rect(fr_drawlist *dl, fr_rect_px r, fr_rgba color)
{
    const float xy[8] = {r.x0, r.y0, r.x1, r.y0, r.x1, r.y1, r.x0, r.y1};
    fr_drawlist_fill(dl, xy, 4, color);
}

void fr_drawlist_text(fr_drawlist *dl, const char *utf8, float x, float y,
                      const fr_text_style *style)
{
    if (!utf8 || !*utf8)
        return;
    if (!(style->size_px > 0) || !isfinite(x) || !isfinite(y) ||
        (style->rotation_deg != 0 && style->rotation_deg != 90)) {
        fr_error_set(&dl->err, FR_ERR_INPUT, "text: bad size, position or rotation");
        return;
    }
    const float xy[2] = {x, y};
    stored_cmd *s = push(dl, FR_DRAW_TEXT, xy, 1, utf8);
    if (s)
        s->cmd.text_style = *style;
}

fr_status fr_drawlist_status(const fr_drawlist *dl, fr_error *err)
{
    if (dl->err.status != FR_OK)
        fr_error_set(err, dl->err.status, "%s", dl->err.message);
    return dl->err.status;
}

int fr_drawlist_width(const fr_drawlist *dl) { return dl->width_px; }
int fr_drawlist_height(const fr_drawlist *dl) { return dl->height_px; }
fr_rgba fr_drawlist_background(const fr_drawlist *dl) { return dl->background; }
size_t fr_drawlist_count(const fr_drawlist *dl) { return dl->n_cmds; }

fr_draw_cmd fr_drawlist_get(const fr_drawlist *dl, size_t i)
{
    const stored_cmd *s = &dl->cmds[i];
    fr_draw_cmd c = s->cmd;
    c.xy_px = dl->points + s->point_offset;
    c.text = c.kind == FR_DRAW_TEXT ? dl->text + s->text_offset : NULL;
    return c;
}
