/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/worker.h - background threads that run queued jobs.
 *
 * The GL context belongs to the thread that made it, so figures are drawn one after another;
 * what follows a figure (PNG encoding, data serialisation, file writes) needs no GL and runs
 * here, beside the drawing of the next figure. Jobs start in submission order (with one
 * thread they also end in it); each job's output must depend only on the job, so results are
 * the same whatever the timing.
 *
 * The error of the earliest submitted job that failed is kept (the same whatever the timing);
 * jobs submitted after it that have not started are freed without running.
 */
#ifndef FLATRIDE_WORKER_H
#define FLATRIDE_WORKER_H

#include <stddef.h>

#include "flatride/status.h"

typedef struct fr_worker fr_worker;

/* Runs one job; returns FR_OK or fills err. */
typedef fr_status (*fr_job_run)(void *job, fr_error *err);
/* Releases one job (run or not). May be NULL. */
typedef void (*fr_job_free)(void *job);

/* Start one thread. queue_slots (>= 1) bounds how many submitted jobs the worker holds,
 * waiting or running, and so the memory they hold. NULL and err set when the thread cannot
 * start. */
fr_worker *fr_worker_start(size_t queue_slots, fr_error *err);
/* As fr_worker_start with n_threads (1..8) threads taking jobs from one queue; queue_slots
 * is raised to n_threads when lower. */
fr_worker *fr_worker_start_threads(size_t n_threads, size_t queue_slots, fr_error *err);

/* As fr_worker_start_threads, for jobs whose work is in two parts: run (any number at once,
 * in any order) and commit (one at a time, in submission order, and only when no earlier job
 * failed): e.g. PNGs encoded on every thread and written to stdout, or over one another's
 * files, in the order a single thread would write them. Jobs are released in that order too. */
fr_worker *fr_worker_start_ordered(size_t n_threads, size_t queue_slots, fr_error *err);

/* Queue job; blocks while the queue is full. Ownership of job passes to the worker. */
void fr_worker_submit(fr_worker *w, fr_job_run run, fr_job_free release, void *job);
/* On an ordered worker: run (may be NULL: nothing to do in parallel), then commit (may be
 * NULL) in submission order. On another worker, commit is not called. */
void fr_worker_submit_ordered(fr_worker *w, fr_job_run run, fr_job_run commit,
                              fr_job_free release, void *job);

/* FR_OK so far, or the first job error (copied into err). Does not wait. */
fr_status fr_worker_status(fr_worker *w, fr_error *err);

/* Run what is queued, stop the thread and free w; the first job error, if any.
 * NULL is a no-op returning FR_OK. */
fr_status fr_worker_finish(fr_worker *w, fr_error *err);

#endif
