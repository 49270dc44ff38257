/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdlib.h>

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(jobs_run_in_order),
        cmocka_unit_test(first_error_stops_the_rest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
