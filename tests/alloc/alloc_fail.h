/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Allocation fault injection for tests (as SQLite's test harness does): linked with
 * -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=strdup,--wrap=free,
 * --wrap=posix_memalign, every allocation
 * the project's code makes goes through a counter; the Nth can be made to fail. Blocks
 * allocated while tracking are remembered, so that the ones still live afterwards (leaks)
 * can be counted and their call sites printed. Allocations inside shared libraries (FreeType,
 * libpng, GSL, inih, cJSON) are not seen: only the project's own calls are.
 */
#ifndef FLATRIDE_TEST_ALLOC_FAIL_H
#define FLATRIDE_TEST_ALLOC_FAIL_H

#include <stddef.h>
#include <stdio.h>

/* Start counting from zero and remembering blocks; fail_at = N > 0 makes the Nth allocation
 * (and only that one) return NULL; 0 fails none. */
void alloc_track_begin(long fail_at);
/* Stop tracking; returns the number of allocations made since alloc_track_begin. */
long alloc_track_end(void);
/* True when the armed failure has happened. */
int alloc_failure_happened(void);
/* Blocks allocated while tracking and not freed; with out, one line per block ("leak: N
 * bytes from <caller address>"). */
size_t alloc_leaks(FILE *out);

/* The call stack (addresses relative to the executable) of the allocation made to fail. */
void alloc_print_failed_site(FILE *out);
/* Call once before alloc_track_begin (loads what the stack capture needs). */
void alloc_warm_up(void);

#endif
