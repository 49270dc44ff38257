/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * A main() for libFuzzer targets in ordinary builds: feeds every file of the directories
 * given (seed corpus, crash regressions) to LLVMFuzzerTestOneInput once (built with
 * FR_REPLAY_FILES: the files given). A crash or abort is
 * the test failing; missing directories are skipped.
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    size_t cap = 1 << 16, len = 0;
    uint8_t *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + len, 1, cap - len, f)) > 0;) {
        len += got;
        if (len == cap) {
            uint8_t *p = realloc(buf, cap * 2);
            if (!p)
                break;
            buf = p;
            cap *= 2;
        }
    }
    fclose(f);
    if (!buf)
        return 0;
    LLVMFuzzerTestOneInput(buf, len);
    free(buf);
    return 1;
}

int main(int argc, char **argv)
{
    int n = 0;
#ifdef FR_REPLAY_FILES
    /* Arguments are files (known-bug inputs), each run in a child so that an abort becomes
     * an ordinary exit status 1 (ctest's WILL_FAIL inverts statuses, not signals). */
    for (int i = 1; i < argc; i++) {
        fflush(stdout);
        pid_t pid = fork();
        if (pid == 0)
            _exit(run_file(argv[i]) ? 0 : 2);
        int status = 0;
        if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
            WEXITSTATUS(status) != 0) {
            printf("%s: %s\n", argv[i],
                   pid > 0 && WIFSIGNALED(status) ? "crashed or aborted" : "failed");
            return 1;
        }
        n++;
    }
    printf("replayed %d inputs\n", n);
    return 0;
#endif
    for (int i = 1; i < argc; i++) {
        DIR *d = opendir(argv[i]);
        if (!d)
            continue;
        for (struct dirent *e; (e = readdir(d));) {
            if (e->d_name[0] == '.')
                continue;
            char path[4096];
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            struct stat st;
            if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
                n += run_file(path);
        }
        closedir(d);
    }
    printf("replayed %d inputs\n", n);
    return 0;
}
