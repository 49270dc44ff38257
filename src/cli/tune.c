/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "tune.h"

#include "flatride/strbuf.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/auxv.h>
#include <unistd.h>

static const char tunable[] = "glibc.malloc.hugetlb=1";

/* valgrind preloads its core into every process it runs */
static int valgrind_preload(const char *ld_preload)
{
    return ld_preload && strstr(ld_preload, "vgpreload") != NULL;
}

int fr_cli_command_draws(const char *cmd)
{
    static const char *const drawing[] = {"figure", "batch", "report", "check", "--version",
                                          "version"};
    for (size_t i = 0; cmd && i < sizeof drawing / sizeof drawing[0]; i++)
        if (!strcmp(cmd, drawing[i]))
            return 1;
    return 0;
}

int fr_cli_tune_plan(const char *cmd, const char *tunables, const char *opt_out,
                     const char *ld_preload, char *out, size_t cap)
{
    if (!fr_cli_command_draws(cmd) || (opt_out && !strcmp(opt_out, "0")))
        return 0;
    /* Whoever set the tunable (we, before the exec, or the user) has the last word: this is
     * also what keeps the re-exec from looping. */
    if (tunables && strstr(tunables, "glibc.malloc.hugetlb"))
        return 0;
    if (valgrind_preload(ld_preload))
        return 0;
    int n = tunables && *tunables ? snprintf(out, cap, "%s:%s", tunables, tunable)
                                  : snprintf(out, cap, "%s", tunable);
    return n > 0 && (size_t)n < cap;
}

void fr_cli_tune_malloc(int argc, char **argv)
{
#if defined(FLATRIDE_SANITIZED)
    /* The sanitizers' allocator replaces glibc's malloc: the tunable would change nothing. */
    (void)argc;
    (void)argv;
#else
    const char *old = getenv("GLIBC_TUNABLES");
    char value[4096];
    if (argc < 2 || !fr_cli_tune_plan(argv[1], old, getenv("FLATRIDE_HUGETLB"),
                                      getenv("LD_PRELOAD"), value, sizeof value))
        return;
    char *saved = old ? fr_str_dup(old) : NULL;
    if ((old && !saved) || setenv("GLIBC_TUNABLES", value, 1) != 0) {
        free(saved);
        return;
    }
    /* Started through the dynamic loader (`ld.so ./flatride ...`), /proc/self/exe is the
     * loader itself, which would take argv[1] for the program to run: the kernel gives a
     * program it loaded with an interpreter that interpreter's base (AT_BASE), and 0 to a
     * loader run as the program. Then run on with the ordinary heap. */
    if (getauxval(AT_BASE) != 0)
        execv("/proc/self/exe", argv);
    /* No /proc, or no exec permission: run on with the ordinary heap, and give children the
     * environment the caller gave us. */
    if (saved)
        setenv("GLIBC_TUNABLES", saved, 1);
    else
        unsetenv("GLIBC_TUNABLES");
    free(saved);
#endif
}

int fr_cli_fast_exit(void)
{
#if defined(FLATRIDE_FAST_EXIT) && !defined(FLATRIDE_SANITIZED)
    return !valgrind_preload(getenv("LD_PRELOAD"));
#else
    return 0;
#endif
}

int fr_cli_finish(int code)
{
    /* What a command printed must have reached stdout: a full disk or a closed pipe behind
     * `flatride vehicle show jaguar > mycar.ini` is a failure, not a 0-byte success. */
    errno = 0;
    int flushed = fflush(stdout);
    int e = errno;
    int failed = flushed != 0 || ferror(stdout);
    if (fclose(stdout) != 0 && !failed) {
        failed = 1;
        e = errno;
    }
    /* A command that failed has said why in its one line already. */
    if (failed && code == 0) {
        fprintf(stderr, "flatride: stdout: write failed: %s\n", e ? strerror(e) : "write error");
        code = 1;
    }
    fflush(stderr);
    if (fr_cli_fast_exit())
        _exit(code);
    return code;
}
