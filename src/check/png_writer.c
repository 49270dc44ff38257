/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "png_writer.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/worker.h"

struct fr_check_png_writer {
    fr_worker *worker;
    fr_image_pool *pool;
};

typedef struct png_job {
    fr_check_png_writer *writer;
    fr_image *img;
    bool pooled;
    char *also; /* NULL, or a second path (in path's allocation) */
    char path[];
} png_job;

static fr_status run_job(void *p, fr_error *err)
{
    png_job *j = p;
    fr_status st = fr_png_write(j->path, j->img, err);
    if (st == FR_OK && j->also)
        st = fr_png_write(j->also, j->img, err);
    return st;
}

static void free_job(void *p)
{
    png_job *j = p;
    if (j->pooled)
        fr_image_pool_give(j->writer->pool, j->img);
    else
        fr_image_destroy(j->img);
    free(j);
}

fr_check_png_writer *fr_check_png_writer_start(size_t n_threads, fr_error *err)
{
    fr_check_png_writer *w = calloc(1, sizeof *w);
    if (!w) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    /* one image being written per thread and one waiting: a few MB each */
    if (!(w->pool = fr_image_pool_create(err)) ||
        !(w->worker = fr_worker_start_threads(n_threads, n_threads + 1, err))) {
        fr_image_pool_destroy(w->pool);
        free(w);
        return NULL;
    }
    return w;
}

fr_image *fr_check_png_writer_image(fr_check_png_writer *w, fr_error *err)
{
    return fr_image_pool_take(w->pool, err);
}

fr_status fr_check_png_writer_submit(fr_check_png_writer *w, fr_image *img, bool pooled,
                                     const char *path, const char *also, fr_error *err)
{
    size_t n_path = strlen(path) + 1, n_also = also ? strlen(also) + 1 : 0;
    png_job *j = malloc(sizeof *j + n_path + n_also);
    if (!j) {
        if (pooled)
            fr_image_pool_give(w->pool, img);
        else
            fr_image_destroy(img);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    *j = (png_job){.writer = w, .img = img, .pooled = pooled};
    memcpy(j->path, path, n_path);
    if (also) {
        j->also = j->path + n_path;
        memcpy(j->also, also, n_also);
    }
    fr_worker_submit(w->worker, run_job, free_job, j);
    return fr_worker_status(w->worker, err);
}

fr_status fr_check_png_writer_finish(fr_check_png_writer *w, fr_error *err)
{
    if (!w)
        return FR_OK;
    fr_status st = fr_worker_finish(w->worker, err);
    fr_image_pool_destroy(w->pool);
    free(w);
    return st;
}
