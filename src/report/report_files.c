/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The report's files: written into a temporary sibling of the output directory, listed with
 * their sha256 in manifest.json, then swapped into place in one step.
 */
#define _GNU_SOURCE /* renameat2(RENAME_EXCHANGE) for the atomic swap, where available */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "flatride/grow.h"
#include "flatride/strbuf.h"
#include "flatride/fileio.h"
#include "flatride/hash.h"
#include "report_private.h"

fr_status rp_files_put(const char *root, const char *rel, const void *data, size_t n_bytes,
                       rp_file *out, fr_error *err)
{
    *out = (rp_file){0};
    size_t path_len = strlen(root) + strlen(rel) + 2;
    char *path = malloc(path_len);
    if (!path)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    snprintf(path, path_len, "%s/%s", root, rel);
    char *slash = strrchr(path, '/');
    fr_status st = FR_OK;
    if (slash && slash > path + strlen(root)) {
        *slash = '\0';
        st = fr_mkdir_p(path, err);
        *slash = '/';
    }
    if (st == FR_OK)
        st = fr_file_write_atomic(path, data, n_bytes, err);
    free(path);
    if (st != FR_OK)
        return st;
    out->path = fr_str_dup(rel);
    if (!out->path)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    fr_sha256_hex(data, n_bytes, out->sha256);
    out->bytes = n_bytes;
    return FR_OK;
}

fr_status rp_files_record(rp_files *f, rp_file *entry, fr_error *err)
{
    if (fr_grow((void **)&f->files, &f->cap, f->n + 1, sizeof *f->files, 32) != FR_OK) {
        free(entry->path);
        *entry = (rp_file){0};
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    f->files[f->n++] = *entry;
    *entry = (rp_file){0};
    return FR_OK;
}

fr_status rp_files_write(rp_files *f, const char *rel, const void *data, size_t n_bytes,
                         fr_error *err)
{
    rp_file e;
    fr_status st = rp_files_put(f->root, rel, data, n_bytes, &e, err);
    return st == FR_OK ? rp_files_record(f, &e, err) : st;
}

static int by_path(const void *a, const void *b)
{
    return strcmp(((const rp_file *)a)->path, ((const rp_file *)b)->path);
}

fr_status rp_files_write_manifest(rp_files *f, fr_error *err)
{
    qsort(f->files, f->n, sizeof f->files[0], by_path);
    fr_strbuf sb = {0};
    /* The format key is how a later run proves the directory is a report it may replace. */
    fr_strbuf_appendf(&sb, "{\n  \"format\": \"%s\",\n  \"format_version\": %d,\n  \"files\": [",
                      RP_REPORT_FORMAT, RP_REPORT_FORMAT_VERSION);
    for (size_t i = 0; i < f->n; i++) {
        /* Paths are generated from [a-z0-9-./] names: no JSON escaping needed. */
        fr_strbuf_appendf(&sb, "%s\n    {\"path\": \"%s\", \"sha256\": \"%s\", \"bytes\": %zu}",
                          i ? "," : "", f->files[i].path, f->files[i].sha256, f->files[i].bytes);
    }
    fr_strbuf_append(&sb, "\n  ]\n}\n");
    if (sb.failed) {
        fr_strbuf_free(&sb);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/manifest.json", f->root);
    fr_status st = fr_file_write_atomic(path, sb.data, sb.len, err);
    fr_strbuf_free(&sb);
    return st;
}

void rp_files_free(rp_files *f)
{
    for (size_t i = 0; i < f->n; i++)
        free(f->files[i].path);
    free(f->files);
    free(f->root);
    *f = (rp_files){0};
}

/* The name of a build beside base: base ".tmp-XXXXXX", base cut so that the whole fits a
 * file name (a 250-byte output name still gets a build beside it). Stale builds are found by
 * the same cut name. */
void rp_build_base(const char *base, char *out, size_t n)
{
    size_t len = strlen(base), max = NAME_MAX - (sizeof RP_BUILD_SUFFIX - 1);
    if (len > max)
        len = max;
    if (len >= n)
        len = n - 1;
    memcpy(out, base, len);
    out[len] = '\0';
}

/* The mode of a new build directory: an existing output's own (0700, setgid kept), else what
 * mkdir would give under the umask, keeping the setgid bit the directory inherited. */
static void set_build_mode(const char *tmp, const char *out_dir)
{
    struct stat st;
    if (stat(out_dir, &st) == 0 && S_ISDIR(st.st_mode)) {
        chmod(tmp, st.st_mode & 07777);
        return;
    }
    mode_t mask = umask(0);
    umask(mask);
    mode_t mode = 0777 & ~mask;
    if (stat(tmp, &st) == 0)
        mode |= st.st_mode & S_ISGID;
    chmod(tmp, mode);
}

fr_status rp_make_temp_dir(const char *out_dir, char **tmp_out, int *lock_fd_out, fr_error *err)
{
    *tmp_out = NULL;
    *lock_fd_out = -1;
    size_t n = strlen(out_dir);
    while (n > 1 && out_dir[n - 1] == '/')
        n--;
    char *parent = malloc(n + 1);
    char *tmp = malloc(n + 16);
    if (!parent || !tmp) {
        free(parent);
        free(tmp);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    memcpy(parent, out_dir, n);
    parent[n] = '\0';
    char *slash = strrchr(parent, '/');
    const char *base = slash ? slash + 1 : parent;
    char cut[NAME_MAX + 1];
    rp_build_base(base, cut, sizeof cut);
    fr_status st = FR_OK;
    if (slash && slash != parent) {
        *slash = '\0';
        st = fr_mkdir_p(parent, err);
        if (st == FR_OK)
            rp_remove_stale_builds(parent, cut);
    } else {
        rp_remove_stale_builds(slash ? "/" : ".", cut);
    }
    size_t dir_len = slash ? (size_t)(slash - parent) + 1 : 0;
    free(parent);
    if (st != FR_OK) {
        free(tmp);
        return st;
    }
    memcpy(tmp, out_dir, dir_len);
    snprintf(tmp + dir_len, n + 16 - dir_len, "%s" RP_BUILD_SUFFIX, cut);
    if (!mkdtemp(tmp)) {
        int e = errno;
        free(tmp);
        return fr_error_set(err, FR_ERR_IO, "%.*s: cannot create a temporary directory beside "
                            "it: %s", (int)n, out_dir, strerror(e));
    }
    set_build_mode(tmp, out_dir);
    int fd = open(tmp, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0 || flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        if (fd >= 0)
            close(fd);
        rmdir(tmp);
        free(tmp);
        return fr_error_set(err, FR_ERR_IO, "%.*s: cannot lock its temporary directory: %s",
                            (int)n, out_dir, strerror(e));
    }
    /* The marker goes in under the lock, so no one sees a marked, unlocked live build. */
    if (rp_mark_build_dir(tmp, err) != FR_OK) {
        close(fd);
        rmdir(tmp);
        free(tmp);
        return err->status;
    }
    *tmp_out = tmp;
    *lock_fd_out = fd;
    return FR_OK;
}

/* Whether dir holds nothing (it is not removed and made again: that would lose its mode,
 * owner and group, and a mount point cannot be removed at all). */
static bool dir_is_empty(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return false;
    bool empty = true;
    for (struct dirent *e; empty && (e = readdir(d));)
        empty = !strcmp(e->d_name, ".") || !strcmp(e->d_name, "..");
    closedir(d);
    return empty;
}

/* Whether dir is the root of a file system mounted there (its parent is on another one). */
static bool is_mount_point(const char *dir, const struct stat *st)
{
    size_t n = strlen(dir);
    char *up = malloc(n + 4);
    if (!up)
        return false;
    snprintf(up, n + 4, "%s/..", dir);
    struct stat pst;
    bool mount = stat(up, &pst) == 0 && (pst.st_dev != st->st_dev || pst.st_ino == st->st_ino);
    free(up);
    return mount;
}

fr_status rp_check_output_dir(const char *out_dir, fr_error *err)
{
    struct stat sb;
    if (lstat(out_dir, &sb) != 0)
        return errno == ENOENT ? FR_OK
                               : fr_error_set(err, FR_ERR_IO, "%s: %s", out_dir, strerror(errno));
    if (S_ISLNK(sb.st_mode))
        return fr_error_set(err, FR_ERR_INPUT, "%s is a symbolic link: a report replaces its "
                            "directory whole and does not follow links; give the directory it "
                            "points to, or another name", out_dir);
    if (!S_ISDIR(sb.st_mode))
        return fr_error_set(err, FR_ERR_INPUT, "%s exists and is not a directory", out_dir);
    if (is_mount_point(out_dir, &sb))
        return fr_error_set(err, FR_ERR_INPUT, "%s is a mount point: a report is built beside "
                            "its directory and renamed into place, which a mount point does not "
                            "allow; give a directory inside it (-o %s/report)", out_dir, out_dir);
    /* An empty directory holds nothing to lose. */
    if (dir_is_empty(out_dir))
        return FR_OK;
    return rp_prove_own_report(out_dir, err);
}

/* A finished report under a build's name must carry the marker while it is there, so that a
 * run killed before removing it leaves something the next run may remove; a report the user
 * keeps under such a name carries none and is never touched. */
static fr_status mark_for_removal(const char *dir, fr_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, RP_BUILD_MARKER);
    struct stat st;
    if (lstat(path, &st) == 0)
        return FR_OK; /* a killed swap's leftover marker: already marked */
    return rp_mark_build_dir(dir, err);
}

fr_status rp_swap_into_place(const char *tmp_dir, const char *out_dir, fr_error *err)
{
    struct stat sb;
    fr_error ignored = {0};
    if (lstat(out_dir, &sb) != 0) {
        if (rename(tmp_dir, out_dir) != 0)
            return fr_error_set(err, FR_ERR_IO, "%s: cannot move the new report into place: %s",
                                out_dir, strerror(errno));
        /* A kill before this leaves a report whose marker its proof accepts. */
        (void)rp_unmark_build_dir(out_dir, &ignored);
        return FR_OK;
    }
    /* Checked again: the directory may have changed while the report was built. */
    if (rp_check_output_dir(out_dir, err) != FR_OK)
        return err->status;
    /* The old report gets the marker before it takes the build's name. */
    if (mark_for_removal(out_dir, err) != FR_OK)
        return err->status;
#ifdef RENAME_EXCHANGE
    if (renameat2(AT_FDCWD, tmp_dir, AT_FDCWD, out_dir, RENAME_EXCHANGE) == 0) {
        (void)rp_unmark_build_dir(out_dir, &ignored);
        fr_remove_tree(tmp_dir); /* now holds the old report */
        return FR_OK;
    }
#endif
    /* Two renames: between them the old report is still whole, marked, under a build's name
     * (removed by the next run if this one is killed there). */
    size_t n = strlen(out_dir);
    char *old = malloc(n + 16);
    if (!old) {
        (void)rp_unmark_build_dir(out_dir, &ignored);
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    size_t tmp_len = strlen(tmp_dir);
    memcpy(old, tmp_dir, tmp_len + 1);
    memcpy(old + tmp_len - 6, "XXXXXX", 6); /* the build's own name with other letters */
    if (!mkdtemp(old) || rmdir(old) != 0 || rename(out_dir, old) != 0) {
        int e = errno;
        free(old);
        (void)rp_unmark_build_dir(out_dir, &ignored);
        return fr_error_set(err, FR_ERR_IO, "%s: cannot move the old report aside: %s", out_dir,
                            strerror(e));
    }
    if (rename(tmp_dir, out_dir) != 0) {
        int e = errno;
        rename(old, out_dir);
        (void)rp_unmark_build_dir(out_dir, &ignored);
        free(old);
        return fr_error_set(err, FR_ERR_IO, "%s: cannot move the new report into place: %s",
                            out_dir, strerror(e));
    }
    (void)rp_unmark_build_dir(out_dir, &ignored);
    fr_remove_tree(old);
    free(old);
    return FR_OK;
}

fr_status rp_dir_build_begin(const char *out_dir, rp_dir_build *b, fr_error *err)
{
    *b = (rp_dir_build){.lock_fd = -1};
    if (rp_check_output_dir(out_dir, err) != FR_OK)
        return err->status;
    b->out_dir = fr_str_dup(out_dir);
    if (!b->out_dir)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    fr_status st = rp_make_temp_dir(out_dir, &b->tmp, &b->lock_fd, err);
    if (st != FR_OK) {
        free(b->out_dir);
        b->out_dir = NULL;
    }
    return st;
}

fr_status rp_dir_build_commit(rp_dir_build *b, fr_error *err)
{
    fr_status st = rp_swap_into_place(b->tmp, b->out_dir, err);
    if (st == FR_OK) {
        free(b->tmp);
        b->tmp = NULL; /* in place now: nothing for abort to remove */
    }
    rp_dir_build_abort(b);
    return st;
}

void rp_dir_build_abort(rp_dir_build *b)
{
    if (b->tmp)
        fr_remove_tree(b->tmp);
    if (b->lock_fd >= 0)
        close(b->lock_fd);
    free(b->tmp);
    free(b->out_dir);
    *b = (rp_dir_build){.lock_fd = -1};
}
