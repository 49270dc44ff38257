/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/fileio.h"

#include <errno.h>
#include <stdbool.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

struct fr_atomic {
    FILE *stream;
    char *target;
    char *temp;     /* NULL: writing straight into a special file (see below) */
};

/* An existing target that is not a regular file (/dev/null, /dev/stdout, a FIFO) is written
 * into directly: renaming a temporary over it would replace the device node itself. */
static fr_atomic *open_special(const char *path, fr_error *err)
{
    fr_atomic *a = calloc(1, sizeof *a);
    char *target = malloc(strlen(path) + 1);
    if (!a || !target) {
        free(a);
        free(target);
        fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
        return NULL;
    }
    strcpy(target, path);
    a->stream = fopen(path, "wb");
    if (!a->stream) {
        fr_error_set(err, FR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
        free(a);
        free(target);
        return NULL;
    }
    a->target = target;
    return a;
}

fr_atomic *fr_atomic_open(const char *path, fr_error *err)
{
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            fr_error_set(err, FR_ERR_IO, "%s: is a directory", path);
            return NULL;
        }
        return open_special(path, err);
    }
    size_t n = strlen(path);
    fr_atomic *a = calloc(1, sizeof *a);
    char *target = malloc(n + 1);
    char *temp = malloc(n + 16);
    if (!a || !target || !temp) {
        free(a);
        free(target);
        free(temp);
        fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
        return NULL;
    }
    memcpy(target, path, n + 1);
    /* A dot-prefixed sibling in the same directory, so rename() stays on one file system. */
    const char *slash = strrchr(path, '/');
    size_t dir_len = slash ? (size_t)(slash - path) + 1 : 0;
    memcpy(temp, path, dir_len);
    temp[dir_len] = '.';
    memcpy(temp + dir_len + 1, path + dir_len, n - dir_len);
    memcpy(temp + n + 1, ".tmpXXXXXX", 11);
    int fd = mkstemp(temp);
    if (fd < 0) {
        fr_error_set(err, FR_ERR_IO, "%s: cannot create file: %s", path, strerror(errno));
        free(a);
        free(target);
        free(temp);
        return NULL;
    }
    /* mkstemp makes 0600; outputs are ordinary files. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    a->stream = fdopen(fd, "wb");
    if (!a->stream) {
        fr_error_set(err, FR_ERR_IO, "%s: %s", path, strerror(errno));
        close(fd);
        unlink(temp);
        free(a);
        free(target);
        free(temp);
        return NULL;
    }
    a->target = target;
    a->temp = temp;
    return a;
}

FILE *fr_atomic_stream(fr_atomic *a)
{
    return a->stream;
}

/* fsync only on request (FLATRIDE_FSYNC=1): the rename already guarantees that a failed or
 * killed run leaves the old file or the new one, never half of either. What fsync adds is
 * the same after a power cut or kernel crash, which costs about 1 ms a file (45 ms of a
 * report's 50 files) for outputs that a rerun reproduces byte for byte. */
static bool want_fsync(void)
{
    const char *v = getenv("FLATRIDE_FSYNC");
    return v && !strcmp(v, "1");
}

static void atomic_free(fr_atomic *a)
{
    free(a->target);
    free(a->temp);
    free(a);
}

fr_status fr_atomic_commit(fr_atomic *a, fr_error *err)
{
    int failed_errno = 0;
    if (ferror(a->stream))
        failed_errno = EIO;
    if (!failed_errno && fflush(a->stream) != 0)
        failed_errno = errno;
    if (!failed_errno && a->temp && want_fsync() && fsync(fileno(a->stream)) != 0)
        failed_errno = errno;
    if (fclose(a->stream) != 0 && !failed_errno)
        failed_errno = errno;
    if (!failed_errno && a->temp && rename(a->temp, a->target) != 0)
        failed_errno = errno;
    if (failed_errno) {
        if (a->temp)
            unlink(a->temp);
        fr_error_set(err, FR_ERR_IO, "%s: write failed: %s", a->target, strerror(failed_errno));
        atomic_free(a);
        return FR_ERR_IO;
    }
    atomic_free(a);
    return FR_OK;
}

void fr_atomic_abort(fr_atomic *a)
{
    if (!a)
        return;
    fclose(a->stream);
    if (a->temp)
        unlink(a->temp);
    atomic_free(a);
}

fr_status fr_file_write_atomic(const char *path, const void *data, size_t n, fr_error *err)
{
    fr_atomic *a = fr_atomic_open(path, err);
    if (!a)
        return err ? err->status : FR_ERR_IO;
    if (n && fwrite(data, 1, n, a->stream) != n) {
        int e = errno;
        fr_atomic_abort(a);
        return fr_error_set(err, FR_ERR_IO, "%s: write failed: %s", path, strerror(e));
    }
    return fr_atomic_commit(a, err);
}

fr_status fr_file_read(const char *path, size_t max_bytes, char **out_data, size_t *out_len,
                       fr_error *err)
{
    *out_data = NULL;
    if (out_len)
        *out_len = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return fr_error_set(err, errno == ENOENT ? FR_ERR_NOT_FOUND : FR_ERR_IO,
                            "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        return fr_error_set(err, FR_ERR_INPUT, "%s: is a directory", path);
    }
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        return fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
    }
    for (;;) {
        if (len + 1 >= cap) {
            if (cap > max_bytes + 1) {
                free(buf);
                fclose(f);
                return fr_error_set(err, FR_ERR_LIMIT, "%s: larger than %zu bytes", path,
                                    max_bytes);
            }
            char *p = realloc(buf, cap * 2);
            if (!p) {
                free(buf);
                fclose(f);
                return fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
            }
            buf = p;
            cap *= 2;
        }
        size_t got = fread(buf + len, 1, cap - 1 - len, f);
        len += got;
        if (got == 0)
            break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return fr_error_set(err, FR_ERR_IO, "%s: read error", path);
    }
    if (len > max_bytes) {
        free(buf);
        return fr_error_set(err, FR_ERR_LIMIT, "%s: larger than %zu bytes", path, max_bytes);
    }
    buf[len] = '\0';
    *out_data = buf;
    if (out_len)
        *out_len = len;
    return FR_OK;
}

fr_status fr_mkdir_p(const char *path, fr_error *err)
{
    size_t n = strlen(path);
    char *p = malloc(n + 1);
    if (!p)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    memcpy(p, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (p[i] != '/' && p[i] != '\0')
            continue;
        char saved = p[i];
        p[i] = '\0';
        if (mkdir(p, 0755) != 0 && errno != EEXIST) {
            int e = errno;
            fr_error_set(err, FR_ERR_IO, "%s: cannot create directory: %s", p, strerror(e));
            free(p);
            return FR_ERR_IO;
        }
        p[i] = saved;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        free(p);
        return fr_error_set(err, FR_ERR_IO, "%s: not a directory", path);
    }
    free(p);
    return FR_OK;
}
