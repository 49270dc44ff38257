/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <pthread.h>
#include <stdlib.h>
#include <time.h>

#include "flatride/worker.h"

typedef struct log {
    int order[100];
    int n_run, n_freed;
} log_t;

typedef struct job {
    log_t *log;
    int id;
    int fail;
} job;

static fr_status run(void *p, fr_error *err)
{
    job *j = p;
    j->log->order[j->log->n_run++] = j->id;
    if (j->fail)
        return fr_error_set(err, FR_ERR_IO, "job %d failed", j->id);
    return FR_OK;
}

static void release(void *p)
{
    job *j = p;
    j->log->n_freed++;
    free(j);
}

static void submit(fr_worker *w, log_t *log, int id, int fail)
{
    job *j = malloc(sizeof *j);
    *j = (job){log, id, fail};
    fr_worker_submit(w, run, release, j);
}

static void jobs_run_in_order(void **state)
{
    (void)state;
    log_t log = {0};
    fr_error err = {0};
    fr_worker *w = fr_worker_start(2, &err); /* a short queue: submit must block, not drop */
    assert_non_null(w);
    for (int i = 0; i < 100; i++)
        submit(w, &log, i, 0);
    assert_int_equal(fr_worker_finish(w, &err), FR_OK);
    assert_int_equal(log.n_run, 100);
    assert_int_equal(log.n_freed, 100);
    for (int i = 0; i < 100; i++)
        assert_int_equal(log.order[i], i);
}

static void first_error_stops_the_rest(void **state)
{
    (void)state;
    log_t log = {0};
    fr_error err = {0};
    fr_worker *w = fr_worker_start(4, &err);
    submit(w, &log, 0, 0);
    submit(w, &log, 1, 1);
    for (int i = 2; i < 10; i++)
        submit(w, &log, i, i == 5);
    assert_int_equal(fr_worker_finish(w, &err), FR_ERR_IO);
    assert_string_equal(err.message, "job 1 failed");
    assert_int_equal(log.n_run, 2);    /* jobs after the failure are not run ... */
    assert_int_equal(log.n_freed, 10); /* ... but every job is freed */
    assert_int_equal(fr_worker_finish(NULL, &err), FR_OK);
}

/* Several threads: every job runs once and is freed once, at most queue_slots at a time;
 * the error kept is the earliest submitted job's, whichever failed first in time. */
typedef struct shared {
    pthread_mutex_t lock;
    int ran[64];
    int active, most_active, n_freed;
} shared;

typedef struct tjob {
    shared *sh;
    int id, fail;
} tjob;

static fr_status trun(void *p, fr_error *err)
{
    tjob *j = p;
    pthread_mutex_lock(&j->sh->lock);
    j->sh->ran[j->id]++;
    if (++j->sh->active > j->sh->most_active)
        j->sh->most_active = j->sh->active;
    pthread_mutex_unlock(&j->sh->lock);
    /* the earlier failing job takes longer, so it fails after the later one */
    struct timespec ts = {0, j->fail == 1 ? 20000000 : 1000000};
    nanosleep(&ts, NULL);
    pthread_mutex_lock(&j->sh->lock);
    j->sh->active--;
    pthread_mutex_unlock(&j->sh->lock);
    return j->fail ? fr_error_set(err, FR_ERR_IO, "job %d failed", j->id) : FR_OK;
}

static void trelease(void *p)
{
    tjob *j = p;
    pthread_mutex_lock(&j->sh->lock);
    j->sh->n_freed++;
    pthread_mutex_unlock(&j->sh->lock);
    free(j);
}

static void threads_share_the_queue(void **state)
{
    (void)state;
    shared sh = {.lock = PTHREAD_MUTEX_INITIALIZER};
    fr_error err = {0};
    fr_worker *w = fr_worker_start_threads(2, 2, &err);
    assert_non_null(w);
    for (int i = 0; i < 64; i++) {
        tjob *j = malloc(sizeof *j);
        *j = (tjob){&sh, i, 0};
        fr_worker_submit(w, trun, trelease, j);
    }
    assert_int_equal(fr_worker_finish(w, &err), FR_OK);
    for (int i = 0; i < 64; i++)
        assert_int_equal(sh.ran[i], 1);
    assert_int_equal(sh.n_freed, 64);
    assert_true(sh.most_active >= 1 && sh.most_active <= 2);
}

static void threads_keep_the_earliest_error(void **state)
{
    (void)state;
    shared sh = {.lock = PTHREAD_MUTEX_INITIALIZER};
    fr_error err = {0};
    fr_worker *w = fr_worker_start_threads(2, 2, &err);
    for (int i = 0; i < 8; i++) {
        tjob *j = malloc(sizeof *j);
        *j = (tjob){&sh, i, i == 2 ? 1 : i == 3 ? 2 : 0};
        fr_worker_submit(w, trun, trelease, j);
    }
    assert_int_equal(fr_worker_finish(w, &err), FR_ERR_IO);
    assert_string_equal(err.message, "job 2 failed");
    assert_int_equal(sh.n_freed, 8);
    for (int i = 5; i < 8; i++) /* started after both failures were known */
        assert_int_equal(sh.ran[i], 0);
}

/* Ordered jobs: run on several threads in any order (the later ones sleep less, so they
 * finish first), committed one at a time in submission order; after a failed job nothing
 * later is committed, and the error is that job's. */
typedef struct ojob {
    pthread_mutex_t *lock;
    int *committed, *n_committed, *n_freed;
    int id, fail_run;
} ojob;

static fr_status orun(void *p, fr_error *err)
{
    ojob *j = p;
    struct timespec ts = {0, (long)(20 - j->id % 20) * 300000L};
    nanosleep(&ts, NULL);
    if (j->fail_run)
        return fr_error_set(err, FR_ERR_IO, "job %d failed", j->id);
    return FR_OK;
}

static fr_status ocommit(void *p, fr_error *err)
{
    (void)err;
    ojob *j = p;
    pthread_mutex_lock(j->lock);
    j->committed[(*j->n_committed)++] = j->id;
    pthread_mutex_unlock(j->lock);
    return FR_OK;
}

static void orelease(void *p)
{
    ojob *j = p;
    pthread_mutex_lock(j->lock);
    (*j->n_freed)++;
    pthread_mutex_unlock(j->lock);
    free(j);
}

static void ordered_run(int fail_at, int *committed, int *n_committed, int *n_freed,
                        fr_error *err, fr_status *st)
{
    pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    fr_worker *w = fr_worker_start_ordered(3, 6, err);
    assert_non_null(w);
    for (int i = 0; i < 40; i++) {
        ojob *j = malloc(sizeof *j);
        *j = (ojob){&lock, committed, n_committed, n_freed, i, i == fail_at};
        fr_worker_submit_ordered(w, orun, ocommit, orelease, j);
    }
    *st = fr_worker_finish(w, err);
}

static void ordered_jobs_commit_in_order(void **state)
{
    (void)state;
    int committed[40], n_committed = 0, n_freed = 0;
    fr_error err = {0};
    fr_status st;
    ordered_run(-1, committed, &n_committed, &n_freed, &err, &st);
    assert_int_equal(st, FR_OK);
    assert_int_equal(n_committed, 40);
    assert_int_equal(n_freed, 40);
    for (int i = 0; i < 40; i++)
        assert_int_equal(committed[i], i);
}

static void ordered_jobs_stop_at_a_failure(void **state)
{
    (void)state;
    int committed[40], n_committed = 0, n_freed = 0;
    fr_error err = {0};
    fr_status st;
    ordered_run(7, committed, &n_committed, &n_freed, &err, &st);
    assert_int_equal(st, FR_ERR_IO);
    assert_string_equal(err.message, "job 7 failed");
    assert_int_equal(n_committed, 7);
    assert_int_equal(n_freed, 40);
    for (int i = 0; i < 7; i++)
        assert_int_equal(committed[i], i);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(jobs_run_in_order),
        cmocka_unit_test(first_error_stops_the_rest),
        cmocka_unit_test(threads_share_the_queue),
        cmocka_unit_test(threads_keep_the_earliest_error),
        cmocka_unit_test(ordered_jobs_commit_in_order),
        cmocka_unit_test(ordered_jobs_stop_at_a_failure),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
