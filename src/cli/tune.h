/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tune.h - how the process starts (malloc tunables) and ends (without teardown). */
#ifndef FLATRIDE_CLI_TUNE_H
#define FLATRIDE_CLI_TUNE_H

#include <stddef.h>

/* For the commands that draw (figure, batch, report, check, --version), run the process
 * again with glibc's malloc asked to back its heap with transparent huge pages
 * (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, added to any tunables already set): llvmpipe's
 * buffers then take about half the page faults, 0.75-0.9x the wall time of one chart. glibc
 * reads the variable only at start-up, hence the exec. Returns only when it does not
 * re-exec: the variable already names the tunable (so it never loops), FLATRIDE_HUGETLB=0
 * opts out, the build has sanitizers (their allocator ignores it), the process runs under
 * valgrind (the new image would run outside it), the command draws nothing, or execv
 * fails. Call first in main, before any other work or output. */
void fr_cli_tune_malloc(int argc, char **argv);

/* The decision behind fr_cli_tune_malloc, without side effects: for command cmd (argv[1],
 * may be NULL) and the current values of GLIBC_TUNABLES, FLATRIDE_HUGETLB and LD_PRELOAD
 * (each NULL when unset), writes the new GLIBC_TUNABLES value into out (cap bytes) and
 * returns 1 when the process should re-exec, else 0. */
int fr_cli_tune_plan(const char *cmd, const char *tunables, const char *opt_out,
                     const char *ld_preload, char *out, size_t cap);

/* Whether cmd (argv[1]) is a command that draws, so loads the renderer (libOSMesa). */
int fr_cli_command_draws(const char *cmd);

/* Before the renderer's library is loaded: when the directory Mesa would keep its own shader
 * cache in cannot be one (not a directory, not writable, an empty XDG_CACHE_HOME), turn
 * Mesa's cache off (MESA_SHADER_CACHE_DISABLE) so that its "---disabling" line does not
 * reach stderr; it would not cache anything there either. Call at start-up, before threads. */
void fr_cli_quiet_mesa_cache(void);

/* Whether the process may end with _exit once its outputs are complete, skipping the GL
 * context's destruction, library destructors and frees (about 12 ms for one chart; the
 * kernel reclaims everything at once). Off in builds without FLATRIDE_FAST_EXIT (the
 * sanitizer and fuzz builds, whose leak checks need the ordinary path) and under valgrind. */
int fr_cli_fast_exit(void);

/* Flush stdout and stderr, then end the process with code: through _exit when
 * fr_cli_fast_exit(), else by returning it (main returns the result). A failed flush of
 * stdout (a full disk behind a redirection) is reported and turns a success into 1. */
int fr_cli_finish(int code);

#endif
