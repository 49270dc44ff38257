/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The value tree that Mustache templates render (see flatride/mustache.h). */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/grow.h"
#include "flatride/mustache.h"

typedef struct mval_pair {
    char *key;
    fr_mval *value;
} mval_pair;

struct fr_mval {
    fr_mval_kind kind;
    bool failed;         /* a set/append into this value failed */
    bool b;
    double num;
    char *str;           /* STRING */
    size_t str_len;
    fr_mval **items;     /* LIST */
    mval_pair *pairs;    /* OBJECT */
    size_t n, cap;       /* items or pairs */
};

static fr_mval *mval_new(fr_mval_kind kind)
{
    fr_mval *v = calloc(1, sizeof *v);
    if (v)
        v->kind = kind;
    return v;
}

fr_mval *fr_mval_null(void) { return mval_new(FR_MVAL_NULL); }
fr_mval *fr_mval_list(void) { return mval_new(FR_MVAL_LIST); }
fr_mval *fr_mval_object(void) { return mval_new(FR_MVAL_OBJECT); }

fr_mval *fr_mval_bool(bool value)
{
    fr_mval *v = mval_new(FR_MVAL_BOOL);
    if (v)
        v->b = value;
    return v;
}

fr_mval *fr_mval_number(double value)
{
    fr_mval *v = mval_new(FR_MVAL_NUMBER);
    if (v)
        v->num = value;
    return v;
}

fr_mval *fr_mval_stringn(const char *utf8, size_t n_bytes)
{
    if (!utf8)
        n_bytes = 0;
    if (n_bytes == SIZE_MAX)
        return NULL;
    fr_mval *v = mval_new(FR_MVAL_STRING);
    if (!v)
        return NULL;
    v->str = malloc(n_bytes + 1);
    if (!v->str) {
        free(v);
        return NULL;
    }
    if (n_bytes)
        memcpy(v->str, utf8, n_bytes);
    v->str[n_bytes] = '\0';
    v->str_len = n_bytes;
    return v;
}

fr_mval *fr_mval_string(const char *utf8)
{
    return fr_mval_stringn(utf8, utf8 ? strlen(utf8) : 0);
}

void fr_mval_destroy(fr_mval *v)
{
    if (!v)
        return;
    free(v->str);
    for (size_t i = 0; v->items && i < v->n; i++)
        fr_mval_destroy(v->items[i]);
    for (size_t i = 0; v->pairs && i < v->n; i++) {
        free(v->pairs[i].key);
        fr_mval_destroy(v->pairs[i].value);
    }
    free(v->items);
    free(v->pairs);
    free(v);
}

/* Room for one more item or pair. */
static bool grow(fr_mval *v, size_t elem_size, void **array)
{
    return fr_grow(array, &v->cap, v->n + 1, elem_size, 8) == FR_OK;
}

static fr_status fail(fr_mval *container, fr_mval *v, fr_status status)
{
    if (container)
        container->failed = true;
    fr_mval_destroy(v);
    return status;
}

fr_status fr_mval_set(fr_mval *obj, const char *key, fr_mval *v)
{
    if (!obj || obj->kind != FR_MVAL_OBJECT || !key)
        return fail(obj, v, FR_ERR_USAGE);
    if (!v)
        return fail(obj, v, FR_ERR_NOMEM);
    if (v->failed)
        obj->failed = true;
    for (size_t i = 0; i < obj->n; i++) {
        if (strcmp(obj->pairs[i].key, key) == 0) {
            fr_mval_destroy(obj->pairs[i].value);
            obj->pairs[i].value = v;
            return FR_OK;
        }
    }
    void *array = obj->pairs;
    if (!grow(obj, sizeof(mval_pair), &array))
        return fail(obj, v, FR_ERR_NOMEM);
    obj->pairs = array;
    char *k = malloc(strlen(key) + 1);
    if (!k)
        return fail(obj, v, FR_ERR_NOMEM);
    strcpy(k, key);
    obj->pairs[obj->n++] = (mval_pair){k, v};
    return FR_OK;
}

fr_status fr_mval_append(fr_mval *list, fr_mval *v)
{
    if (!list || list->kind != FR_MVAL_LIST)
        return fail(list, v, FR_ERR_USAGE);
    if (!v)
        return fail(list, v, FR_ERR_NOMEM);
    if (v->failed)
        list->failed = true;
    void *array = list->items;
    if (!grow(list, sizeof(fr_mval *), &array))
        return fail(list, v, FR_ERR_NOMEM);
    list->items = array;
    list->items[list->n++] = v;
    return FR_OK;
}

fr_status fr_mval_set_string(fr_mval *obj, const char *key, const char *utf8)
{
    return fr_mval_set(obj, key, fr_mval_string(utf8));
}

fr_status fr_mval_set_number(fr_mval *obj, const char *key, double value)
{
    return fr_mval_set(obj, key, fr_mval_number(value));
}

fr_status fr_mval_set_bool(fr_mval *obj, const char *key, bool value)
{
    return fr_mval_set(obj, key, fr_mval_bool(value));
}

fr_status fr_mval_set_stringf(fr_mval *obj, const char *key, const char *fmt, ...)
{
    fr_strbuf sb = {0};
    va_list ap;
    va_start(ap, fmt);
    char small[256];
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0)
        return fail(obj, NULL, FR_ERR_USAGE);
    fr_mval *v;
    if ((size_t)n < sizeof small) {
        v = fr_mval_stringn(small, (size_t)n);
    } else {
        if (!fr_strbuf_reserve(&sb, (size_t)n + 1))
            return fail(obj, NULL, FR_ERR_NOMEM);
        va_start(ap, fmt);
        vsnprintf(sb.data, (size_t)n + 1, fmt, ap);
        va_end(ap);
        v = fr_mval_stringn(sb.data, (size_t)n);
        fr_strbuf_free(&sb);
    }
    return fr_mval_set(obj, key, v);
}

fr_mval *fr_mval_copy(const fr_mval *v)
{
    if (!v)
        return NULL;
    fr_mval *c;
    switch (v->kind) {
    case FR_MVAL_STRING:
        return fr_mval_stringn(v->str, v->str_len);
    case FR_MVAL_LIST:
        c = fr_mval_list();
        for (size_t i = 0; c && i < v->n; i++)
            fr_mval_append(c, fr_mval_copy(v->items[i]));
        break;
    case FR_MVAL_OBJECT:
        c = fr_mval_object();
        for (size_t i = 0; c && i < v->n; i++)
            fr_mval_set(c, v->pairs[i].key, fr_mval_copy(v->pairs[i].value));
        break;
    default:
        c = mval_new(v->kind);
        if (c) {
            c->b = v->b;
            c->num = v->num;
        }
        return c;
    }
    if (c && c->failed) {
        fr_mval_destroy(c);
        return NULL;
    }
    return c;
}

bool fr_mval_failed(const fr_mval *v)
{
    if (!v || v->failed)
        return true;
    /* A value set into a container after the container was itself inserted marks only its
     * own container: look through the whole tree (once per page, cheap). */
    if (v->kind == FR_MVAL_LIST)
        for (size_t i = 0; i < v->n; i++)
            if (fr_mval_failed(v->items[i]))
                return true;
    if (v->kind == FR_MVAL_OBJECT)
        for (size_t i = 0; i < v->n; i++)
            if (fr_mval_failed(v->pairs[i].value))
                return true;
    return false;
}

fr_mval_kind fr_mval_kind_of(const fr_mval *v)
{
    return v ? v->kind : FR_MVAL_NULL;
}

const fr_mval *fr_mval_get(const fr_mval *obj, const char *key)
{
    if (!obj || obj->kind != FR_MVAL_OBJECT || !key)
        return NULL;
    for (size_t i = 0; i < obj->n; i++)
        if (strcmp(obj->pairs[i].key, key) == 0)
            return obj->pairs[i].value;
    return NULL;
}

size_t fr_mval_length(const fr_mval *v)
{
    return v && (v->kind == FR_MVAL_LIST || v->kind == FR_MVAL_OBJECT) ? v->n : 0;
}

const fr_mval *fr_mval_item(const fr_mval *list, size_t i)
{
    if (!list || list->kind != FR_MVAL_LIST || i >= list->n)
        return NULL;
    return list->items[i];
}

const char *fr_mval_str(const fr_mval *v)
{
    return v && v->kind == FR_MVAL_STRING ? v->str : NULL;
}

double fr_mval_num(const fr_mval *v)
{
    if (!v)
        return 0;
    if (v->kind == FR_MVAL_NUMBER)
        return v->num;
    if (v->kind == FR_MVAL_BOOL)
        return v->b ? 1 : 0;
    return 0;
}
