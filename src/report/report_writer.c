/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The report's writer thread. The GL context lives on the main thread, so figures are drawn
 * one after the other there; serialising the data (CSV) and encoding the PNG of figure k
 * takes about as long again and needs no GL, so it runs here while figure k+1 is computed
 * and drawn. Every file's bytes depend only on its own item, so the output is the same
 * whatever the timing; the manifest is sorted before it is written.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/image.h"
#include "report_private.h"

enum { QUEUE_SLOTS = 2 }; /* bounds the memory held by waiting jobs (images are ~5 MB) */

typedef struct job {
    fr_dataset *data;       /* owned */
    fr_image *image;        /* owned; NULL for tables */
    char csv_rel[160];
    char png_rel[160];
} job;

struct rp_writer {
    rp_files *files;        /* only this thread writes into it until rp_writer_finish */
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    job queue[QUEUE_SLOTS];
    size_t head, count;
    bool closing;
    fr_error err;           /* first failure of any job; later jobs are only freed */
    double data_ms, encode_ms;
};

static void free_job(job *j)
{
    fr_dataset_destroy(j->data);
    fr_image_destroy(j->image);
    memset(j, 0, sizeof *j);
}

static void run_job(rp_writer *w, job *j)
{
    if (w->err.status != FR_OK)
        return;
    double t0 = rp_now_ms();
    fr_strbuf csv = {0};
    fr_status st = fr_dataset_write_csv(j->data, &csv, &w->err);
    if (st == FR_OK && csv.failed)
        st = fr_error_set(&w->err, FR_ERR_NOMEM, "out of memory");
    if (st == FR_OK)
        st = rp_files_write(w->files, j->csv_rel, csv.data ? csv.data : "", csv.len, &w->err);
    fr_strbuf_free(&csv);
    double t1 = rp_now_ms();
    w->data_ms += t1 - t0;
    if (st != FR_OK || !j->image)
        return;
    uint8_t *png = NULL;
    size_t png_len = 0;
    st = fr_png_encode(j->image, &png, &png_len, &w->err);
    if (st == FR_OK)
        rp_files_write(w->files, j->png_rel, png, png_len, &w->err);
    free(png);
    w->encode_ms += rp_now_ms() - t1;
}

static void *writer_main(void *arg)
{
    rp_writer *w = arg;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        while (w->count == 0 && !w->closing)
            pthread_cond_wait(&w->changed, &w->lock);
        if (w->count == 0)
            break;
        job j = w->queue[w->head];
        pthread_mutex_unlock(&w->lock);
        run_job(w, &j);
        free_job(&j);
        pthread_mutex_lock(&w->lock);
        w->head = (w->head + 1) % QUEUE_SLOTS;
        w->count--;
        pthread_cond_broadcast(&w->changed);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

rp_writer *rp_writer_start(rp_files *files, fr_error *err)
{
    rp_writer *w = calloc(1, sizeof *w);
    if (!w) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    w->files = files;
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    if (pthread_create(&w->thread, NULL, writer_main, w) != 0) {
        pthread_cond_destroy(&w->changed);
        pthread_mutex_destroy(&w->lock);
        free(w);
        fr_error_set(err, FR_ERR_NOMEM, "report: cannot start the writer thread");
        return NULL;
    }
    return w;
}

fr_status rp_writer_submit(rp_writer *w, fr_dataset *data, const fr_image *image,
                           const char *csv_rel, const char *png_rel, fr_error *err)
{
    job j = {.data = data};
    snprintf(j.csv_rel, sizeof j.csv_rel, "%s", csv_rel);
    if (image) {
        /* The renderer reuses its image for the next figure: the job keeps a copy. */
        j.image = fr_image_create(image->width_px, image->height_px, err);
        if (!j.image) {
            fr_dataset_destroy(data);
            return err->status;
        }
        for (int y = 0; y < image->height_px; y++)
            memcpy(fr_image_at(j.image, 0, y), fr_image_at(image, 0, y),
                   3 * (size_t)image->width_px);
        snprintf(j.png_rel, sizeof j.png_rel, "%s", png_rel);
    }
    pthread_mutex_lock(&w->lock);
    while (w->count == QUEUE_SLOTS)
        pthread_cond_wait(&w->changed, &w->lock);
    w->queue[(w->head + w->count) % QUEUE_SLOTS] = j;
    w->count++;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    return FR_OK;
}

fr_status rp_writer_finish(rp_writer *w, fr_report_stats *stats, fr_error *err)
{
    if (!w)
        return FR_OK;
    pthread_mutex_lock(&w->lock);
    w->closing = true;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    pthread_join(w->thread, NULL);
    pthread_cond_destroy(&w->changed);
    pthread_mutex_destroy(&w->lock);
    fr_status st = w->err.status;
    if (st != FR_OK)
        fr_error_set(err, st, "%s", w->err.message);
    if (stats) {
        stats->data_ms += w->data_ms;
        stats->encode_ms += w->encode_ms;
    }
    free(w);
    return st;
}
