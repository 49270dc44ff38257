/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Which directories flatride may delete: a finished report it wrote (its manifest carries
 * flatride's format key and lists every file in the directory) and a build directory of a
 * killed run (flatride's marker inside, nobody holding its lock). Anything else belongs to the
 * user and is never replaced or removed, whatever its name.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "flatride/fileio.h"
#include "report_private.h"

/* A report's manifest is about 100 bytes per file; a report has a few hundred files. */
enum { OWNED_MANIFEST_MAX_BYTES = 16 << 20, OWNED_MAX_DEPTH = 8 };

typedef struct listing {
    const char **paths; /* sorted; point into the cJSON document */
    size_t n;
} listing;

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static bool listed(const listing *l, const char *rel)
{
    return l->n && bsearch(&rel, l->paths, l->n, sizeof *l->paths, cmp_str) != NULL;
}

/* Read at most max bytes of the regular file name inside dir_fd (no symlink followed). */
static char *read_small_file(int dir_fd, const char *name, size_t max, size_t *len_out)
{
    int fd = openat(dir_fd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return NULL;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || (size_t)st.st_size > max) {
        close(fd);
        return NULL;
    }
    size_t n = (size_t)st.st_size;
    char *buf = malloc(n + 1);
    size_t got = 0;
    while (buf && got < n) {
        ssize_t r = read(fd, buf + got, n - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (!buf || got != n) {
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *len_out = n;
    return buf;
}

/* Every entry under dir_fd must be a directory or a regular file the listing names (or the
 * manifest itself at the top). Says in why what is not. */
static bool walk_all_listed(int dir_fd, const char *prefix, int depth, const listing *l,
                            char *why, size_t why_n)
{
    if (depth > OWNED_MAX_DEPTH) {
        snprintf(why, why_n, "'%.200s' is nested deeper than a report", prefix);
        return false;
    }
    DIR *d = fdopendir(dir_fd);
    if (!d) {
        close(dir_fd);
        snprintf(why, why_n, "cannot read it: %s", strerror(errno));
        return false;
    }
    bool ok = true;
    for (struct dirent *e; ok && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char rel[4096];
        if ((size_t)snprintf(rel, sizeof rel, "%s%s", prefix, e->d_name) >= sizeof rel) {
            snprintf(why, why_n, "a path in it is too long");
            ok = false;
            break;
        }
        struct stat st;
        if (fstatat(dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
            snprintf(why, why_n, "'%.200s': %s", rel, strerror(errno));
            ok = false;
        } else if (S_ISDIR(st.st_mode)) {
            int sub = openat(dirfd(d), e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            size_t len = strlen(rel);
            if (sub < 0 || len + 2 > sizeof rel) {
                if (sub >= 0)
                    close(sub);
                snprintf(why, why_n, "cannot read '%.200s'", rel);
                ok = false;
            } else {
                rel[len] = '/';
                rel[len + 1] = '\0';
                ok = walk_all_listed(sub, rel, depth + 1, l, why, why_n);
            }
        } else if (!S_ISREG(st.st_mode)) {
            snprintf(why, why_n, "'%.200s' is not a regular file", rel);
            ok = false;
        } else if (!(depth == 0 && (!strcmp(rel, "manifest.json") ||
                                    !strcmp(rel, RP_BUILD_MARKER))) &&
                   !listed(l, rel)) {
            /* (the marker: a run killed just after its swap left it in the new report) */
            snprintf(why, why_n, "'%.200s' is not listed in its manifest.json", rel);
            ok = false;
        }
    }
    closedir(d);
    return ok;
}

/* The proof on an open directory: flatride's manifest, and nothing it does not list. */
static bool owned_report_fd(int dir_fd, char *why, size_t why_n)
{
    size_t len = 0;
    char *text = read_small_file(dir_fd, "manifest.json", OWNED_MANIFEST_MAX_BYTES, &len);
    if (!text) {
        snprintf(why, why_n, "no readable manifest.json");
        return false;
    }
    cJSON *doc = cJSON_ParseWithLength(text, len);
    free(text);
    const cJSON *format = cJSON_GetObjectItemCaseSensitive(doc, "format");
    const cJSON *version = cJSON_GetObjectItemCaseSensitive(doc, "format_version");
    const cJSON *files = cJSON_GetObjectItemCaseSensitive(doc, "files");
    if (!cJSON_IsString(format) || strcmp(format->valuestring, RP_REPORT_FORMAT) != 0 ||
        !cJSON_IsNumber(version) || version->valuedouble < 1 || !cJSON_IsArray(files)) {
        cJSON_Delete(doc);
        snprintf(why, why_n, "its manifest.json was not written by flatride");
        return false;
    }
    listing l = {0};
    int n = cJSON_GetArraySize(files);
    l.paths = calloc(n > 0 ? (size_t)n : 1, sizeof *l.paths);
    bool ok = l.paths != NULL;
    const cJSON *f;
    cJSON_ArrayForEach(f, files)
    {
        const cJSON *p = cJSON_GetObjectItemCaseSensitive(f, "path");
        if (!ok || !cJSON_IsString(p)) {
            ok = false;
            break;
        }
        l.paths[l.n++] = p->valuestring;
    }
    if (!ok) {
        snprintf(why, why_n, "its manifest.json was not written by flatride");
    } else {
        qsort(l.paths, l.n, sizeof *l.paths, cmp_str);
        /* fdopendir takes the descriptor it is given; the caller keeps dir_fd. */
        int walk_fd = fcntl(dir_fd, F_DUPFD_CLOEXEC, 0);
        ok = walk_fd >= 0 && walk_all_listed(walk_fd, "", 0, &l, why, why_n);
        if (walk_fd < 0)
            snprintf(why, why_n, "cannot read it: %s", strerror(errno));
    }
    free(l.paths);
    cJSON_Delete(doc);
    return ok;
}

fr_status rp_prove_own_report(const char *dir, fr_error *err)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return fr_error_set(err, FR_ERR_IO, "%s: %s", dir, strerror(errno));
    char why[512] = "";
    bool ok = owned_report_fd(fd, why, sizeof why);
    close(fd);
    if (ok)
        return FR_OK;
    return fr_error_set(err, FR_ERR_INPUT,
                        "%s exists and is not a report flatride wrote (%s): refusing to replace "
                        "it; remove it or choose another output directory", dir, why);
}

fr_status rp_mark_build_dir(const char *tmp_dir, fr_error *err)
{
    char path[4096];
    if ((size_t)snprintf(path, sizeof path, "%s/%s", tmp_dir, RP_BUILD_MARKER) >= sizeof path)
        return fr_error_set(err, FR_ERR_IO, "%s: path too long", tmp_dir);
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0)
        return fr_error_set(err, FR_ERR_IO, "%s: cannot create: %s", path, strerror(errno));
    size_t n = strlen(RP_BUILD_MARKER_TEXT);
    ssize_t w = write(fd, RP_BUILD_MARKER_TEXT, n);
    int e = errno;
    if (close(fd) != 0 && w == (ssize_t)n) {
        w = -1;
        e = errno;
    }
    if (w != (ssize_t)n) {
        unlink(path);
        return fr_error_set(err, FR_ERR_IO, "%s: write failed: %s", path,
                            w < 0 ? strerror(e) : "short write");
    }
    return FR_OK;
}

fr_status rp_unmark_build_dir(const char *tmp_dir, fr_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", tmp_dir, RP_BUILD_MARKER);
    if (unlink(path) != 0)
        return fr_error_set(err, FR_ERR_IO, "%s: cannot remove: %s", path, strerror(errno));
    return FR_OK;
}

/* Whether the directory (dir_fd) holds only flatride's marker cut short (a prefix of its
 * text): what a run killed while writing the marker leaves. An empty directory is not taken
 * for one: it may be the user's. */
static bool marker_cut_short_fd(int dir_fd)
{
    int walk_fd = fcntl(dir_fd, F_DUPFD_CLOEXEC, 0);
    DIR *d = walk_fd >= 0 ? fdopendir(walk_fd) : NULL;
    if (!d) {
        if (walk_fd >= 0)
            close(walk_fd);
        return false;
    }
    bool only_marker = true, has_marker = false;
    for (struct dirent *e; only_marker && (e = readdir(d));) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        has_marker = strcmp(e->d_name, RP_BUILD_MARKER) == 0;
        only_marker = has_marker;
    }
    closedir(d);
    if (!only_marker || !has_marker)
        return false;
    size_t len = 0;
    char *marker = read_small_file(dir_fd, RP_BUILD_MARKER, 4096, &len);
    bool prefix = marker && len < strlen(RP_BUILD_MARKER_TEXT) &&
                  memcmp(marker, RP_BUILD_MARKER_TEXT, len) == 0;
    free(marker);
    return prefix;
}

/* Whether the directory path is a build of a killed run: ours (same owner, flatride's marker
 * inside, or only that marker cut short) and unlocked. A build in progress holds the lock, so
 * it fails the test; so does everything the user made, a finished report the user keeps
 * under such a name included (a swap marks the old report before it takes the build's
 * name). Returns the directory's descriptor, holding its lock (close it after the removal),
 * or -1. */
static int lock_stale_own_build(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return -1;
    struct stat st;
    bool ok = fstat(fd, &st) == 0 && st.st_uid == geteuid();
    if (ok) {
        size_t len = 0;
        char *marker = read_small_file(fd, RP_BUILD_MARKER, 4096, &len);
        ok = (marker && strcmp(marker, RP_BUILD_MARKER_TEXT) == 0) || marker_cut_short_fd(fd);
        free(marker);
    }
    if (ok && flock(fd, LOCK_EX | LOCK_NB) == 0)
        return fd;
    close(fd);
    return -1;
}

void rp_remove_stale_builds(const char *parent, const char *base)
{
    DIR *d = opendir(parent);
    if (!d)
        return;
    size_t base_len = strlen(base);
    for (struct dirent *e; (e = readdir(d));) {
        const char *name = e->d_name;
        if (strncmp(name, base, base_len) != 0 ||
            strncmp(name + base_len, RP_BUILD_SUFFIX, sizeof RP_BUILD_SUFFIX - 7) != 0 ||
            strlen(name + base_len + sizeof RP_BUILD_SUFFIX - 7) != 6)
            continue;
        char path[4096];
        if ((size_t)snprintf(path, sizeof path, "%s/%s", parent, name) >= sizeof path)
            continue;
        int fd = lock_stale_own_build(path);
        if (fd >= 0) {
            fr_remove_tree(path);
            close(fd);
        }
    }
    closedir(d);
}
