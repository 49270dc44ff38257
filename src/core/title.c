/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Titles composed from their fields (flatride/title.h): the one place that decides how a
 * course reference and a vehicle's name join the words. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/title.h"

typedef struct out_buf {
    char *p;
    size_t size, len; /* len counts every byte asked for, as snprintf */
} out_buf;

static void put(out_buf *b, const char *s)
{
    if (!s)
        return;
    size_t n = strlen(s);
    if (b->size && b->len + 1 < b->size) {
        size_t room = b->size - 1 - b->len;
        memcpy(b->p + b->len, s, n < room ? n : room);
    }
    b->len += n;
}

static bool has(const char *s)
{
    return s && *s;
}

size_t fr_title_compose(const fr_title *t, const fr_title_options *o, char *out,
                        size_t out_size)
{
    fr_title_options all = {.course_ref = true, .vehicle = true};
    if (!o)
        o = &all;
    out_buf b = {.p = out, .size = out_size};
    bool compare = o->vehicles && o->n_vehicles > 0;
    bool own_vehicle = o->vehicle && !compare && has(t->vehicle);
    bool ref = o->course_ref && has(t->ref);
    if (own_vehicle && t->vehicle_form == FR_VEHICLE_LEAD) {
        put(&b, t->vehicle);
        put(&b, ": ");
    }
    if (ref && t->ref_form == FR_REF_LEAD) {
        put(&b, t->ref);
        put(&b, ": ");
    }
    put(&b, t->text);
    if (ref && t->ref_form == FR_REF_PAREN) {
        put(&b, " (");
        put(&b, t->ref);
        put(&b, ")");
    } else if (ref && t->ref_form == FR_REF_COMMA) {
        put(&b, ", ");
        put(&b, t->ref);
    }
    put(&b, t->after);
    for (const fr_title *next = t->then; next; next = next->then) {
        size_t at = b.len < out_size ? b.len : (out_size ? out_size - 1 : 0);
        b.len += fr_title_compose(&(fr_title){.text = next->text, .ref = next->ref,
                                              .ref_form = next->ref_form, .after = next->after},
                                  &(fr_title_options){.course_ref = o->course_ref},
                                  out_size ? out + at : NULL, out_size - at);
    }
    if (own_vehicle && t->vehicle_form == FR_VEHICLE_TRAIL) {
        put(&b, ": ");
        put(&b, t->vehicle);
        put(&b, t->detail);
    }
    for (size_t i = 0; compare && o->vehicle && i < o->n_vehicles; i++) {
        put(&b, i ? " vs " : ": ");
        put(&b, o->vehicles[i]);
    }
    if (out_size)
        out[b.len < out_size ? b.len : out_size - 1] = '\0';
    return b.len;
}

/* Copy s to *at and advance it; NULL stays NULL. */
static const char *keep(const char *s, char **at)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    memcpy(*at, s, n);
    const char *kept = *at;
    *at += n;
    return kept;
}

static size_t bytes_of(const fr_title *t)
{
    const char *parts[] = {t->text, t->ref, t->after, t->vehicle, t->detail};
    size_t bytes = sizeof(fr_title);
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        bytes += parts[i] ? strlen(parts[i]) + 1 : 0;
    return bytes;
}

fr_title *fr_title_dup(const fr_title *t)
{
    size_t bytes = 0, n = 0;
    for (const fr_title *p = t; p; p = p->then, n++)
        bytes += bytes_of(p);
    /* the titles first (aligned as an array), then every string */
    fr_title *copy = malloc(bytes);
    if (!copy)
        return NULL;
    char *at = (char *)(copy + n);
    size_t k = 0;
    for (const fr_title *p = t; p; p = p->then, k++) {
        fr_title *c = &copy[k];
        *c = *p;
        c->text = keep(p->text, &at);
        c->ref = keep(p->ref, &at);
        c->after = keep(p->after, &at);
        c->vehicle = keep(p->vehicle, &at);
        c->detail = keep(p->detail, &at);
        c->then = p->then ? &copy[k + 1] : NULL;
    }
    return copy;
}

void fr_title_free(fr_title *t)
{
    free(t);
}
