/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The --wrap allocator (see alloc_fail.h). Test-only global state: the counter and the table
 * of live blocks, guarded by one mutex (the report's writer thread allocates too). */
#include "alloc_fail.h"

#include <errno.h>
#include <execinfo.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
char *__wrap_strdup(const char *s);
void __wrap_free(void *p);
int __real_posix_memalign(void **p, size_t alignment, size_t n);
int __wrap_posix_memalign(void **p, size_t alignment, size_t n);

extern char __executable_start; /* the linker's: where the (PIE) executable is loaded */

enum { TABLE_SIZE = 1 << 18 }; /* live blocks tracked at once (power of two) */
#define TOMBSTONE ((void *)1)

typedef struct block {
    void *ptr;
    size_t bytes;
    void *caller;
} block;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static block *table;
static int tracking;
static long count, fail_at;
static int failed;
enum { FRAMES = 10 };
static void *failed_stack[FRAMES]; /* where the failed allocation was asked for */
static int failed_depth;

static size_t slot_of(const void *p)
{
    uintptr_t h = (uintptr_t)p;
    h ^= h >> 17;
    h *= 0x9E3779B97F4A7C15ull;
    return (size_t)(h >> 40) & (TABLE_SIZE - 1);
}

static void remember(void *p, size_t bytes, void *caller)
{
    for (size_t i = slot_of(p), k = 0; k < TABLE_SIZE; i = (i + 1) & (TABLE_SIZE - 1), k++)
        if (!table[i].ptr || table[i].ptr == TOMBSTONE) {
            table[i] = (block){p, bytes, caller};
            return;
        }
}

static void forget(void *p)
{
    for (size_t i = slot_of(p), k = 0; k < TABLE_SIZE && table[i].ptr; i = (i + 1) & (TABLE_SIZE - 1), k++)
        if (table[i].ptr == p) {
            table[i].ptr = TOMBSTONE;
            return;
        }
}

/* One more allocation: false when this is the one to fail. */
static int may_allocate(void)
{
    if (!tracking)
        return 1;
    count++;
    if (fail_at > 0 && count == fail_at) {
        failed = 1;
        failed_depth = backtrace(failed_stack, FRAMES);
        return 0;
    }
    return 1;
}

void alloc_track_begin(long n)
{
    pthread_mutex_lock(&lock);
    if (!table)
        table = __real_calloc(TABLE_SIZE, sizeof *table);
    else
        memset(table, 0, TABLE_SIZE * sizeof *table);
    count = 0;
    fail_at = n;
    failed = 0;
    tracking = 1;
    pthread_mutex_unlock(&lock);
}

long alloc_track_end(void)
{
    pthread_mutex_lock(&lock);
    tracking = 0;
    long n = count;
    pthread_mutex_unlock(&lock);
    return n;
}

int alloc_failure_happened(void)
{
    return failed;
}

void alloc_print_failed_site(FILE *out)
{
    fprintf(out, "  failed allocation asked for at (addr2line -f -e the test):");
    for (int i = 1; i < failed_depth; i++)
        fprintf(out, " 0x%zx", (size_t)((char *)failed_stack[i] - &__executable_start));
    fputc('\n', out);
}

void alloc_warm_up(void)
{
    void *frames[2];
    backtrace(frames, 2); /* loads libgcc's unwinder now, not inside a failing malloc */
}

size_t alloc_leaks(FILE *out)
{
    size_t n = 0;
    pthread_mutex_lock(&lock);
    for (size_t i = 0; table && i < TABLE_SIZE; i++)
        if (table[i].ptr && table[i].ptr != TOMBSTONE) {
            n++;
            if (out)
                fprintf(out, "leak: %zu bytes from %p (addr2line -f -e the test 0x%zx)\n",
                        table[i].bytes, table[i].caller,
                        (size_t)((char *)table[i].caller - &__executable_start));
        }
    pthread_mutex_unlock(&lock);
    return n;
}

static void *track(void *p, size_t bytes, void *caller)
{
    if (p && tracking)
        remember(p, bytes, caller);
    return p;
}

void *__wrap_malloc(size_t n)
{
    pthread_mutex_lock(&lock);
    void *p = may_allocate() ? track(__real_malloc(n), n, __builtin_return_address(0)) : NULL;
    pthread_mutex_unlock(&lock);
    return p;
}

void *__wrap_calloc(size_t n, size_t size)
{
    pthread_mutex_lock(&lock);
    void *p = may_allocate() ? track(__real_calloc(n, size), n * size, __builtin_return_address(0))
                             : NULL;
    pthread_mutex_unlock(&lock);
    return p;
}

void *__wrap_realloc(void *old, size_t n)
{
    pthread_mutex_lock(&lock);
    void *p = NULL;
    if (may_allocate()) {
        p = __real_realloc(old, n);
        if (p && tracking) {
            if (old)
                forget(old);
            remember(p, n, __builtin_return_address(0));
        }
    }
    pthread_mutex_unlock(&lock);
    return p;
}

int __wrap_posix_memalign(void **out, size_t alignment, size_t n)
{
    pthread_mutex_lock(&lock);
    int rc = ENOMEM;
    if (may_allocate()) {
        rc = __real_posix_memalign(out, alignment, n);
        if (rc == 0)
            track(*out, n, __builtin_return_address(0));
    }
    pthread_mutex_unlock(&lock);
    return rc;
}

char *__wrap_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    pthread_mutex_lock(&lock);
    char *p = may_allocate() ? __real_malloc(n) : NULL;
    if (p) {
        memcpy(p, s, n);
        track(p, n, __builtin_return_address(0));
    }
    pthread_mutex_unlock(&lock);
    return p;
}

void __wrap_free(void *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&lock);
    if (table)
        forget(p);
    __real_free(p);
    pthread_mutex_unlock(&lock);
}
