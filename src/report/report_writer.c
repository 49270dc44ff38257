/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The report's writer: the CSV and PNG of figure k are made and written on worker threads
 * (flatride/worker.h) while figure k+1 is computed and drawn on the main thread, which owns
 * the GL context. The job takes the drawn page (flatride/output.h) and the backend draws the
 * next figure into a recycled image (no copy of the pixels). Every file's bytes depend only on its own item, so
 * the output is the same whatever the timing; the manifest is sorted before it is written.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/dataset.h"
#include "flatride/output.h"
#include "flatride/worker.h"
#include "flatride/clock.h"
#include "report_private.h"

/* One figure being encoded per thread and no job waiting (images are 4.8 MB): PNG deflate
 * is the longest of the report's chains (~20 ms a figure against ~15 ms of drawing), so with
 * one thread the main thread waited for it while the model thread idled; with two (the
 * default on two cores), whichever core is free encodes. Each job writes its own files. */

struct rp_writer {
    fr_worker *worker;
    pthread_mutex_t lock;   /* guards files and the times */
    rp_files *files;        /* only the workers write into it until rp_writer_finish */
    double data_ms, encode_ms; /* the workers' time, read after they have stopped */
};

/* Write one file and record it for the manifest. */
static fr_status put(rp_writer *w, const char *rel, const void *data, size_t n, fr_error *err)
{
    rp_file e;
    fr_status st = rp_files_put(w->files->root, rel, data, n, &e, err);
    if (st != FR_OK)
        return st;
    pthread_mutex_lock(&w->lock);
    st = rp_files_record(w->files, &e, err);
    pthread_mutex_unlock(&w->lock);
    return st;
}

static void add_time(rp_writer *w, double *total_ms, double ms)
{
    pthread_mutex_lock(&w->lock);
    *total_ms += ms;
    pthread_mutex_unlock(&w->lock);
}

typedef struct job {
    rp_writer *writer;
    fr_dataset *data;       /* owned */
    rp_csv csv;             /* owned: data formatted ahead, or not ready */
    fr_output_page *page;   /* owned: the drawn figure, NULL for tables */
    char csv_rel[160];
    char fig_rel[160];      /* the figure's file */
} job;

static void free_job(void *p)
{
    job *j = p;
    fr_dataset_destroy(j->data);
    rp_csv_free(&j->csv);
    fr_output_page_free(j->page);
    free(j);
}

static fr_status run_job(void *p, fr_error *err)
{
    job *j = p;
    rp_writer *w = j->writer;
    double t0 = fr_clock_ms();
    fr_status st = FR_OK;
    if (j->csv_rel[0]) { /* the comparison report writes figures only */
        st = rp_csv_ensure(j->data, &j->csv, err);
        const fr_strbuf *csv = &j->csv.text;
        if (st == FR_OK)
            st = put(w, j->csv_rel, csv->data ? csv->data : "", csv->len, err);
    }
    double t1 = fr_clock_ms();
    add_time(w, &w->data_ms, t1 - t0 + j->csv.ms);
    if (st != FR_OK || !j->page)
        return st;
    uint8_t *bytes = NULL;
    size_t n_bytes = 0;
    st = fr_output_page_encode(j->page, &bytes, &n_bytes, err);
    if (st == FR_OK)
        st = put(w, j->fig_rel, bytes, n_bytes, err);
    free(bytes);
    add_time(w, &w->encode_ms, fr_clock_ms() - t1);
    return st;
}

fr_status rp_csv_ensure(const fr_dataset *data, rp_csv *csv, fr_error *err)
{
    if (csv->ready)
        return FR_OK;
    fr_strbuf_free(&csv->text);
    fr_status st = fr_dataset_write_csv(data, &csv->text, err);
    if (st == FR_OK && csv->text.failed)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    csv->ready = st == FR_OK;
    if (!csv->ready)
        fr_strbuf_free(&csv->text);
    return st;
}

void rp_csv_format(const fr_dataset *data, rp_csv *csv)
{
    double t0 = fr_clock_ms();
    *csv = (rp_csv){0};
    fr_error err = {0}; /* a failure is formatted and reported again by whoever writes it */
    (void)rp_csv_ensure(data, csv, &err);
    csv->ms = fr_clock_ms() - t0;
}

void rp_csv_free(rp_csv *csv)
{
    fr_strbuf_free(&csv->text);
    *csv = (rp_csv){0};
}

/* The job takes csv's text (a zeroed csv: the job formats data itself). */
static void take_csv(job *j, rp_csv *csv)
{
    if (!csv)
        return;
    j->csv = *csv;
    *csv = (rp_csv){0};
}

rp_writer *rp_writer_start(rp_files *files, size_t n_threads, fr_error *err)
{
    rp_writer *w = calloc(1, sizeof *w);
    if (!w) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    w->files = files;
    pthread_mutex_init(&w->lock, NULL);
    w->worker = fr_worker_start_threads(n_threads, n_threads, err);
    if (!w->worker) {
        pthread_mutex_destroy(&w->lock);
        free(w);
        return NULL;
    }
    return w;
}

fr_status rp_writer_submit(rp_writer *w, fr_dataset *data, rp_csv *csv, fr_output_page *page,
                           const char *csv_rel, const char *fig_rel, fr_error *err)
{
    job *j = calloc(1, sizeof *j);
    if (!j) {
        fr_dataset_destroy(data);
        if (csv)
            rp_csv_free(csv);
        fr_output_page_free(page);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    j->writer = w;
    j->data = data;
    take_csv(j, csv);
    j->page = page;
    snprintf(j->csv_rel, sizeof j->csv_rel, "%s", csv_rel ? csv_rel : "");
    snprintf(j->fig_rel, sizeof j->fig_rel, "%s", fig_rel);
    fr_worker_submit(w->worker, run_job, free_job, j);
    /* A failed write stops the report at the next item rather than at the end. */
    return fr_worker_status(w->worker, err);
}

fr_status rp_writer_finish(rp_writer *w, fr_report_stats *stats, fr_error *err)
{
    if (!w)
        return FR_OK;
    fr_status st = fr_worker_finish(w->worker, err);
    pthread_mutex_destroy(&w->lock);
    if (stats) {
        stats->data_ms += w->data_ms;
        stats->encode_ms += w->encode_ms;
    }
    free(w);
    return st;
}
