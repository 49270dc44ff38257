/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/worker.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>

typedef struct slot {
    fr_job_run run;
    fr_job_free release;
    void *job;
} slot;

struct fr_worker {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    slot *queue;
    size_t cap, head, count;
    bool closing;
    fr_error err; /* written by the thread under lock */
};

static void *worker_main(void *arg)
{
    fr_worker *w = arg;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        while (w->count == 0 && !w->closing)
            pthread_cond_wait(&w->changed, &w->lock);
        if (w->count == 0)
            break;
        slot s = w->queue[w->head];
        bool failed = w->err.status != FR_OK;
        pthread_mutex_unlock(&w->lock);
        fr_error e = {0};
        fr_status st = failed ? FR_OK : s.run(s.job, &e);
        if (s.release)
            s.release(s.job);
        pthread_mutex_lock(&w->lock);
        if (st != FR_OK && w->err.status == FR_OK)
            w->err = e;
        w->head = (w->head + 1) % w->cap;
        w->count--;
        pthread_cond_broadcast(&w->changed);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

fr_worker *fr_worker_start(size_t queue_slots, fr_error *err)
{
    fr_worker *w = calloc(1, sizeof *w);
    slot *q = calloc(queue_slots ? queue_slots : 1, sizeof *q);
    if (!w || !q) {
        free(w);
        free(q);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    w->queue = q;
    w->cap = queue_slots ? queue_slots : 1;
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    if (pthread_create(&w->thread, NULL, worker_main, w) != 0) {
        pthread_cond_destroy(&w->changed);
        pthread_mutex_destroy(&w->lock);
        free(q);
        free(w);
        fr_error_set(err, FR_ERR_NOMEM, "cannot start a worker thread");
        return NULL;
    }
    return w;
}

void fr_worker_submit(fr_worker *w, fr_job_run run, fr_job_free release, void *job)
{
    pthread_mutex_lock(&w->lock);
    while (w->count == w->cap)
        pthread_cond_wait(&w->changed, &w->lock);
    w->queue[(w->head + w->count) % w->cap] = (slot){run, release, job};
    w->count++;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
}

fr_status fr_worker_status(fr_worker *w, fr_error *err)
{
    pthread_mutex_lock(&w->lock);
    fr_status st = w->err.status;
    if (st != FR_OK)
        fr_error_set(err, st, "%s", w->err.message);
    pthread_mutex_unlock(&w->lock);
    return st;
}

fr_status fr_worker_finish(fr_worker *w, fr_error *err)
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
    free(w->queue);
    free(w);
    return st;
}
