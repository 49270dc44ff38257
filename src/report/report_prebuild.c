/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The report's model thread: runs each item's model part (fr_item_build: applies check,
 * dataset, chart description) ahead of the main thread, which owns the GL context
 * and only lays out and draws. Without it the main thread computed, drew and waited for the
 * rasteriser in turn, and its chain was the report's wall time. The thread also formats each
 * item's CSV, which would otherwise lengthen the writer threads' chain (PNG deflate), the
 * longest of the three. With several threads (report --jobs N), each takes the next item not
 * yet begun, so items are begun in the order the report asks for them; each result depends
 * only on its item, so the output is the same whatever the timing and the number of threads.
 * At most AHEAD + threads results wait (datasets and CSV text of a few MB). The comparison
 * report uses the same threads for its two vehicles: each item for the base, then for the
 * candidate, with no CSV (it writes none).
 */
#include <fenv.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>

#include "flatride/dataset.h"
#include "flatride/pipeline.h"
#include "report_private.h"

/* Three items ahead: the model thread fills the ~50 ms in which the main thread loads
 * libOSMesa and creates the context (one ahead: 4% slower wall time, same peak memory). */
enum { AHEAD = 3, MAX_THREADS = 8 };

/* One item of the list: what the model thread made of it, once done. */
typedef struct slot {
    const fr_figure_def *def;
    const fr_vehicle *vehicle;
    fr_item_built built;
    rp_csv csv;  /* the item's data as CSV (not ready where formatting failed) */
    bool done;
} slot;

struct rp_prebuild {
    pthread_t threads[MAX_THREADS];
    size_t n_threads;
    size_t begun;                  /* items a thread has taken to build */
    size_t ahead;                  /* items begun and not taken at most: AHEAD + threads */
    pthread_mutex_t lock;
    pthread_cond_t changed;
    bool review;                   /* fr_item_request.review of every item */
    bool csv;                      /* format each item's data as CSV too */
    const rp_figure_look *look;    /* the size of every figure (NULL: standard) */
    slot *items;
    size_t n, taken;
    bool closing;
    fenv_t fenv; /* the main thread's floating-point environment */
};

static void *prebuild_main(void *arg)
{
    rp_prebuild *p = arg;
    /* The same arithmetic as on the main thread, where the figures (and their checksums)
     * have always been computed: rounding and denormal modes are per thread, and GL drivers
     * may change them on theirs. */
    (void)fesetenv(&p->fenv);
    for (;;) {
        pthread_mutex_lock(&p->lock);
        while (!p->closing && p->begun < p->n && p->begun >= p->taken + p->ahead)
            pthread_cond_wait(&p->changed, &p->lock);
        bool stop = p->closing || p->begun >= p->n;
        size_t i = stop ? 0 : p->begun++;
        pthread_mutex_unlock(&p->lock);
        if (stop)
            break;
        /* the plan asked fr_item_applies already and gave only the items that apply */
        fr_item_request req = {.def = p->items[i].def, .vehicle = p->items[i].vehicle,
                               .applies_checked = true, .review = p->review};
        rp_figure_look_apply(p->look, p->items[i].def, &req);
        fr_item_built b;
        fr_item_build(&req, &b);
        rp_csv csv = {0};
        if (p->csv && b.status == FR_OK && b.data)
            rp_csv_format(b.data, &csv);
        pthread_mutex_lock(&p->lock);
        p->items[i].built = b;
        p->items[i].csv = csv;
        p->items[i].done = true;
        pthread_cond_broadcast(&p->changed);
        pthread_mutex_unlock(&p->lock);
    }
    return NULL;
}

/* Slot i is defs[i / n_vehicles] for vehicles[i % n_vehicles]. */
static rp_prebuild *start(const fr_vehicle *const *vehicles, size_t n_vehicles, bool review,
                          const rp_figure_look *look, bool csv, const fr_figure_def *const *defs,
                          size_t n_defs, size_t n_threads, fr_error *err)
{
    size_t n = n_defs * n_vehicles;
    n_threads = n_threads < 1 ? 1 : n_threads > MAX_THREADS ? MAX_THREADS : n_threads;
    rp_prebuild *p = calloc(1, sizeof *p);
    slot *items = calloc(n ? n : 1, sizeof *items);
    if (!p || !items) {
        free(p);
        free(items);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    for (size_t i = 0; i < n; i++) {
        items[i].def = defs[i / n_vehicles];
        items[i].vehicle = vehicles[i % n_vehicles];
    }
    p->items = items;
    p->n = n;
    p->review = review;
    p->csv = csv;
    p->ahead = AHEAD + n_threads; /* set before any thread reads it */
    p->look = look;
    (void)fegetenv(&p->fenv);
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->changed, NULL);
    for (; p->n_threads < n_threads; p->n_threads++)
        if (pthread_create(&p->threads[p->n_threads], NULL, prebuild_main, p) != 0)
            break;
    if (p->n_threads < n_threads) {
        pthread_mutex_lock(&p->lock);
        p->closing = true;
        pthread_cond_broadcast(&p->changed);
        pthread_mutex_unlock(&p->lock);
        for (size_t t = 0; t < p->n_threads; t++)
            pthread_join(p->threads[t], NULL);
        for (size_t i = 0; i < n; i++)
            if (items[i].done) {
                fr_item_built_release(&items[i].built);
                rp_csv_free(&items[i].csv);
            }
        pthread_cond_destroy(&p->changed);
        pthread_mutex_destroy(&p->lock);
        free(items);
        free(p);
        fr_error_set(err, FR_ERR_NOMEM, "cannot start a thread");
        return NULL;
    }
    return p;
}

rp_prebuild *rp_prebuild_start(const fr_vehicle *v, bool review, const rp_figure_look *look,
                               const fr_figure_def *const *defs, size_t n, size_t n_threads,
                               fr_error *err)
{
    return start(&v, 1, review, look, true, defs, n, n_threads, err);
}

rp_prebuild *rp_prebuild_start_pair(const fr_vehicle *const *pair, bool review,
                                    const fr_figure_def *const *defs, size_t n,
                                    size_t n_threads, fr_error *err)
{
    return start(pair, 2, review, NULL, false, defs, n, n_threads, err);
}

bool rp_prebuild_take(rp_prebuild *p, const fr_figure_def *def, fr_item_built *out,
                      rp_csv *csv_out)
{
    if (!p)
        return false;
    pthread_mutex_lock(&p->lock);
    bool next = p->taken < p->n && p->items[p->taken].def == def;
    if (next) {
        slot *it = &p->items[p->taken];
        while (!it->done)
            pthread_cond_wait(&p->changed, &p->lock);
        *out = it->built;
        *csv_out = it->csv;
        it->built = (fr_item_built){0};
        it->csv = (rp_csv){0};
        p->taken++;
        pthread_cond_broadcast(&p->changed);
    }
    pthread_mutex_unlock(&p->lock);
    return next;
}

void rp_prebuild_stop(rp_prebuild *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->lock);
    p->closing = true;
    pthread_cond_broadcast(&p->changed);
    pthread_mutex_unlock(&p->lock);
    for (size_t t = 0; t < p->n_threads; t++)
        pthread_join(p->threads[t], NULL);
    for (size_t i = 0; i < p->n; i++) /* taken ones are zeroed; unbuilt ones hold nothing */
        if (p->items[i].done) {
            fr_item_built_release(&p->items[i].built);
            rp_csv_free(&p->items[i].csv);
        }
    pthread_cond_destroy(&p->changed);
    pthread_mutex_destroy(&p->lock);
    free(p->items);
    free(p);
}
