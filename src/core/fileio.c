/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _GNU_SOURCE /* flock; fopencookie, so that a failed write's errno is kept */
#include "flatride/fileio.h"
#include "flatride/grow.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

/* A temporary is ".NAME" TEMP_TAG "PID-XXXXXX" beside NAME. The tag, the writer's pid in
 * the name and the writer's flock on the open file are what prove a leftover is flatride's
 * own and its writer gone; a file without all three is never removed. */
#define TEMP_TAG ".tmp-flatride-"

struct fr_atomic {
    FILE *stream;
    int fd;
    int write_errno; /* errno of the first failed write(2); 0 while all went well */
    char *target;
    char *temp;     /* NULL: writing straight into a special file (see below) */
};

/* The stream writes through these so that the reason of a failed write (EFBIG, ENOSPC, EIO)
 * reaches the message; stdio's error flag alone does not say why. */
static ssize_t cookie_write(void *cookie, const char *buf, size_t n)
{
    fr_atomic *a = cookie;
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(a->fd, buf + done, n - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            if (!a->write_errno)
                a->write_errno = w < 0 ? errno : EIO;
            errno = a->write_errno;
            return done ? (ssize_t)done : -1;
        }
        done += (size_t)w;
    }
    return (ssize_t)done;
}

static int cookie_close(void *cookie)
{
    fr_atomic *a = cookie;
    int rc = close(a->fd);
    a->fd = -1;
    return rc;
}

/* A write stream on fd whose failures are recorded in a; NULL (fd still open) on failure. */
static FILE *open_stream(fr_atomic *a, int fd)
{
    a->fd = fd;
    a->write_errno = 0;
    cookie_io_functions_t io = {.write = cookie_write, .close = cookie_close};
    return fopencookie(a, "wb", io);
}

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
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    a->stream = fd >= 0 ? open_stream(a, fd) : NULL;
    if (!a->stream) {
        fr_error_set(err, FR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
        if (fd >= 0)
            close(fd);
        free(a);
        free(target);
        return NULL;
    }
    a->target = target;
    return a;
}

/* Whether the process pid is certainly gone (not merely someone else's). */
static bool pid_is_dead(long pid)
{
    return pid > 0 && pid != (long)getpid() && kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

/* A killed writer's temporary: "." base TEMP_TAG "PID-XXXXXX", a regular file of ours, its
 * writer dead, its lock free. */
static bool stale_own_temp(int dir_fd, const char *name, const char *base, size_t base_len)
{
    static const size_t tag_len = sizeof TEMP_TAG - 1;
    if (name[0] != '.' || strncmp(name + 1, base, base_len) != 0 ||
        strncmp(name + 1 + base_len, TEMP_TAG, tag_len) != 0)
        return false;
    const char *p = name + 1 + base_len + tag_len;
    char *end;
    errno = 0;
    long pid = strtol(p, &end, 10);
    if (end == p || *p < '1' || *p > '9' || errno || *end != '-' || strlen(end + 1) != 6 ||
        !pid_is_dead(pid))
        return false;
    int fd = openat(dir_fd, name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return false;
    struct stat st;
    bool stale = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == geteuid() &&
                 flock(fd, LOCK_EX | LOCK_NB) == 0;
    if (stale)
        unlinkat(dir_fd, name, 0);
    close(fd);
    return stale;
}

/* Remove what killed earlier writes left behind: temp holds dir "." base, base base_len
 * bytes long (best effort: failures are silent, the new write does not depend on them). */
static void remove_stale_temps(const char *temp, size_t dir_len, size_t base_len)
{
    char dir[4096];
    if (dir_len >= sizeof dir)
        return;
    if (dir_len) {
        memcpy(dir, temp, dir_len);
        dir[dir_len] = '\0';
    } else {
        strcpy(dir, ".");
    }
    const char *base = temp + dir_len + 1;
    DIR *d = opendir(dir);
    if (!d)
        return;
    for (struct dirent *e; (e = readdir(d));)
        stale_own_temp(dirfd(d), e->d_name, base, base_len);
    closedir(d);
}

/* The base name a temporary carries: the target's, cut so that "." base TEMP_TAG
 * "PID-XXXXXX" fits a file name (a 250-byte output name still gets its temporary). The stale
 * temporaries of a target are found by the same cut name. */
static size_t temp_base_len(size_t base_len, int suffix_len)
{
    size_t max = NAME_MAX - 1 - (size_t)suffix_len;
    return base_len < max ? base_len : max;
}

/* The file an output replaces: a symlink is written through (its target is replaced, the
 * link stays), as a shell's `>` would; anything else is the path itself. malloc'ed. */
static char *resolve_target(const char *path)
{
    struct stat lst;
    if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode)) {
        char *real = realpath(path, NULL);
        if (real)
            return real;
        /* a dangling link: replaced by the new file, as before */
    }
    size_t n = strlen(path);
    char *copy = malloc(n + 1);
    if (copy)
        memcpy(copy, path, n + 1);
    return copy;
}

fr_atomic *fr_atomic_open(const char *path, fr_error *err)
{
    struct stat st;
    bool exists = stat(path, &st) == 0;
    if (exists && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            fr_error_set(err, FR_ERR_IO, "%s: is a directory", path);
            return NULL;
        }
        return open_special(path, err);
    }
    char *target = resolve_target(path);
    if (!target) {
        fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
        return NULL;
    }
    size_t n = strlen(target);
    /* A dot-prefixed sibling in the same directory, so rename() stays on one file system. */
    const char *slash = strrchr(target, '/');
    size_t dir_len = slash ? (size_t)(slash - target) + 1 : 0;
    if (dir_len == n) {
        fr_error_set(err, FR_ERR_IO, "%s: is a directory", path);
        free(target);
        return NULL;
    }
    char suffix[64];
    int suffix_len = snprintf(suffix, sizeof suffix, TEMP_TAG "%ld-XXXXXX", (long)getpid());
    size_t base_len = temp_base_len(n - dir_len, suffix_len);
    fr_atomic *a = calloc(1, sizeof *a);
    char *temp = malloc(dir_len + base_len + 2 + (size_t)suffix_len);
    if (!a || !temp) {
        free(a);
        free(target);
        free(temp);
        fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
        return NULL;
    }
    memcpy(temp, target, dir_len);
    temp[dir_len] = '.';
    memcpy(temp + dir_len + 1, target + dir_len, base_len);
    memcpy(temp + dir_len + 1 + base_len, suffix, (size_t)suffix_len + 1);
    remove_stale_temps(temp, dir_len, base_len);
    int fd = mkstemp(temp);
    if (fd < 0) {
        fr_error_set(err, FR_ERR_IO, "%s: cannot create file: %s", path, strerror(errno));
        free(a);
        free(target);
        free(temp);
        return NULL;
    }
    /* Held until the stream is closed: a later run leaves a locked temporary alone. */
    (void)flock(fd, LOCK_EX | LOCK_NB);
    /* mkstemp makes 0600. A file replaced keeps its mode (a 0600 file stays private); a new
     * one gets what the umask gives an ordinary file. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, exists ? st.st_mode & 07777 : 0666 & ~mask);
    a->stream = open_stream(a, fd);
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
        failed_errno = a->write_errno ? a->write_errno : EIO;
    if (!failed_errno && fflush(a->stream) != 0)
        failed_errno = a->write_errno ? a->write_errno : errno;
    if (!failed_errno && a->temp && want_fsync() && fsync(a->fd) != 0)
        failed_errno = errno;
    if (fclose(a->stream) != 0 && !failed_errno)
        failed_errno = a->write_errno ? a->write_errno : errno;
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
        int e = a->write_errno ? a->write_errno : EIO;
        fr_atomic_abort(a);
        return fr_error_set(err, FR_ERR_IO, "%s: write failed: %s", path, strerror(e));
    }
    return fr_atomic_commit(a, err);
}

/* regular_only: opened without blocking (a FIFO's open waits for a writer) and refused
 * unless it is a regular file. */
static fr_status read_file(const char *path, size_t max_bytes, bool regular_only,
                           char **out_data, size_t *out_len, fr_error *err)
{
    *out_data = NULL;
    if (out_len)
        *out_len = 0;
    int fd = open(path, O_RDONLY | O_CLOEXEC | (regular_only ? O_NONBLOCK : 0));
    if (fd < 0)
        return fr_error_set(err, errno == ENOENT ? FR_ERR_NOT_FOUND : FR_ERR_IO,
                            "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        close(fd);
        return fr_error_set(err, FR_ERR_INPUT, "%s: is a directory", path);
    }
    if (regular_only && !S_ISREG(st.st_mode)) {
        close(fd);
        return fr_error_set(err, FR_ERR_INPUT, "%s: not a regular file", path);
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        int e = errno;
        close(fd);
        return fr_error_set(err, FR_ERR_NOMEM, "%s: cannot read: %s", path, strerror(e));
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
            if (fr_grow((void **)&buf, &cap, len + 2, 1, cap) != FR_OK) {
                free(buf);
                fclose(f);
                return fr_error_set(err, FR_ERR_NOMEM, "%s: out of memory", path);
            }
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

fr_status fr_file_read(const char *path, size_t max_bytes, char **out_data, size_t *out_len,
                       fr_error *err)
{
    return read_file(path, max_bytes, false, out_data, out_len, err);
}

fr_status fr_file_read_regular(const char *path, size_t max_bytes, char **out_data,
                               size_t *out_len, fr_error *err)
{
    return read_file(path, max_bytes, true, out_data, out_len, err);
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
        if (mkdir(p, 0777) != 0 && errno != EEXIST) { /* the umask decides */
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
        struct stat lst;
        if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
            return fr_error_set(err, FR_ERR_IO, "%s: a symbolic link to %s, not to a directory",
                                path, stat(path, &st) == 0 ? "a file" : "nothing");
        return fr_error_set(err, FR_ERR_IO, "%s: not a directory", path);
    }
    free(p);
    return FR_OK;
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    remove(path);
    return 0; /* go on: what can be removed is */
}

void fr_remove_tree(const char *dir)
{
    nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}
