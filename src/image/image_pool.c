/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Images handed between the drawing thread and a PNG writer thread. Without it every figure
 * copied its 4.8 MB of pixels into a freshly allocated image: the kernel cleared the new
 * pages (huge pages: 2 MB at a time), the copy touched them again, and the image was freed
 * after encoding. Passing the drawn image to the writer and drawing the next figure into a
 * recycled one does neither. The pool is small: a writer queue of N jobs keeps at most N + 2
 * images in flight, and images beyond what it keeps are freed.
 */
#include <pthread.h>
#include <stdlib.h>

#include "flatride/image.h"

enum { POOL_KEEP = 6 };

struct fr_image_pool {
    pthread_mutex_t lock;
    fr_image *kept[POOL_KEEP];
    size_t n;
};

fr_image_pool *fr_image_pool_create(fr_error *err)
{
    fr_image_pool *p = calloc(1, sizeof *p);
    if (!p) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    pthread_mutex_init(&p->lock, NULL);
    return p;
}

fr_image *fr_image_pool_take(fr_image_pool *p, fr_error *err)
{
    fr_image *img = NULL;
    pthread_mutex_lock(&p->lock);
    if (p->n > 0)
        img = p->kept[--p->n];
    pthread_mutex_unlock(&p->lock);
    return img ? img : fr_image_create(1, 1, err);
}

void fr_image_pool_give(fr_image_pool *p, fr_image *img)
{
    if (!img)
        return;
    pthread_mutex_lock(&p->lock);
    if (p->n < POOL_KEEP) {
        p->kept[p->n++] = img;
        img = NULL;
    }
    pthread_mutex_unlock(&p->lock);
    fr_image_destroy(img);
}

void fr_image_pool_destroy(fr_image_pool *p)
{
    if (!p)
        return;
    for (size_t i = 0; i < p->n; i++)
        fr_image_destroy(p->kept[i]);
    pthread_mutex_destroy(&p->lock);
    free(p);
}
