/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/worker.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>

enum { MAX_THREADS = 8 };

typedef struct slot {
    fr_job_run run;
    fr_job_run commit; /* ordered workers: run after every earlier job's, in order */
    fr_job_free release;
    void *job;
    uint64_t seq; /* submission number */
} slot;

struct fr_worker {
    pthread_t threads[MAX_THREADS];
    size_t n_threads;
    pthread_mutex_t lock;
    pthread_cond_t changed;
    slot *queue;       /* jobs not yet taken, in submission order */
    size_t cap, head, waiting, running;
    uint64_t next_seq;
    bool closing;
    bool ordered;      /* jobs end (commit, release) in submission order */
    uint64_t next_end; /* ordered: the submission number whose turn it is to end */
    fr_error err;      /* the failure of the earliest submitted job that failed */
    uint64_t err_seq;  /* its submission number */
};

static void *worker_main(void *arg)
{
    fr_worker *w = arg;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        while (w->waiting == 0 && !w->closing)
            pthread_cond_wait(&w->changed, &w->lock);
        if (w->waiting == 0)
            break;
        slot s = w->queue[w->head];
        w->head = (w->head + 1) % w->cap;
        w->waiting--;
        w->running++;
        /* A job taken after a failure of an earlier one is freed without running. */
        bool failed = w->err.status != FR_OK && w->err_seq < s.seq;
        pthread_mutex_unlock(&w->lock);
        fr_error e = {0};
        fr_status st = failed || !s.run ? FR_OK : s.run(s.job, &e);
        pthread_mutex_lock(&w->lock);
        if (st != FR_OK && (w->err.status == FR_OK || s.seq < w->err_seq)) {
            w->err = e;
            w->err_seq = s.seq;
        }
        if (w->ordered) {
            /* Every earlier job has ended when this one's turn comes, so whether one of them
             * failed is known, the same whatever the timing. */
            while (w->next_end != s.seq)
                pthread_cond_wait(&w->changed, &w->lock);
            bool earlier_failed = w->err.status != FR_OK && w->err_seq < s.seq;
            if (s.commit && st == FR_OK && !failed && !earlier_failed) {
                pthread_mutex_unlock(&w->lock);
                fr_error_clear(&e);
                st = s.commit(s.job, &e);
                pthread_mutex_lock(&w->lock);
                if (st != FR_OK && (w->err.status == FR_OK || s.seq < w->err_seq)) {
                    w->err = e;
                    w->err_seq = s.seq;
                }
            }
        }
        pthread_mutex_unlock(&w->lock);
        if (s.release)
            s.release(s.job);
        pthread_mutex_lock(&w->lock);
        if (w->ordered)
            w->next_end++;
        w->running--;
        pthread_cond_broadcast(&w->changed);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

static void stop_threads(fr_worker *w)
{
    pthread_mutex_lock(&w->lock);
    w->closing = true;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    for (size_t i = 0; i < w->n_threads; i++)
        pthread_join(w->threads[i], NULL);
}

static fr_worker *start(size_t n_threads, size_t queue_slots, bool ordered, fr_error *err);

fr_worker *fr_worker_start_threads(size_t n_threads, size_t queue_slots, fr_error *err)
{
    return start(n_threads, queue_slots, false, err);
}

fr_worker *fr_worker_start_ordered(size_t n_threads, size_t queue_slots, fr_error *err)
{
    return start(n_threads, queue_slots, true, err);
}

static fr_worker *start(size_t n_threads, size_t queue_slots, bool ordered, fr_error *err)
{
    if (n_threads < 1)
        n_threads = 1;
    if (n_threads > MAX_THREADS)
        n_threads = MAX_THREADS;
    if (queue_slots < n_threads)
        queue_slots = n_threads;
    fr_worker *w = calloc(1, sizeof *w);
    slot *q = calloc(queue_slots, sizeof *q);
    if (!w || !q) {
        free(w);
        free(q);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    w->queue = q;
    w->cap = queue_slots;
    w->ordered = ordered;
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    for (; w->n_threads < n_threads; w->n_threads++)
        if (pthread_create(&w->threads[w->n_threads], NULL, worker_main, w) != 0)
            break;
    if (w->n_threads < n_threads) {
        stop_threads(w);
        pthread_cond_destroy(&w->changed);
        pthread_mutex_destroy(&w->lock);
        free(q);
        free(w);
        fr_error_set(err, FR_ERR_NOMEM, "cannot start a worker thread");
        return NULL;
    }
    return w;
}

fr_worker *fr_worker_start(size_t queue_slots, fr_error *err)
{
    return fr_worker_start_threads(1, queue_slots, err);
}

static void submit(fr_worker *w, fr_job_run run, fr_job_run commit, fr_job_free release,
                   void *job)
{
    pthread_mutex_lock(&w->lock);
    while (w->waiting + w->running >= w->cap)
        pthread_cond_wait(&w->changed, &w->lock);
    w->queue[(w->head + w->waiting) % w->cap] = (slot){run, commit, release, job, w->next_seq++};
    w->waiting++;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
}

void fr_worker_submit(fr_worker *w, fr_job_run run, fr_job_free release, void *job)
{
    submit(w, run, NULL, release, job);
}

void fr_worker_submit_ordered(fr_worker *w, fr_job_run run, fr_job_run commit,
                              fr_job_free release, void *job)
{
    submit(w, run, commit, release, job);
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
    stop_threads(w);
    pthread_cond_destroy(&w->changed);
    pthread_mutex_destroy(&w->lock);
    fr_status st = w->err.status;
    if (st != FR_OK)
        fr_error_set(err, st, "%s", w->err.message);
    free(w->queue);
    free(w);
    return st;
}
