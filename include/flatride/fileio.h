/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/fileio.h - whole-file reads and atomic writes.
 *
 * Every output flatride writes goes through fr_atomic_*: the bytes go to a temporary file in
 * the target's directory, are flushed (and fsync'ed when FLATRIDE_FSYNC=1), and only then
 * renamed over the target. A failed, interrupted or killed write leaves the previous file
 * (or no file) in place. Without FLATRIDE_FSYNC=1 a power cut or kernel crash shortly after
 * a write may leave the previous or an empty file: outputs are reproducible, a rerun makes
 * them again.
 * An existing target that is not a regular file (/dev/null, a FIFO) is written into directly,
 * never replaced; a directory is an error. A target that is a symlink is written through: the
 * file it points to is replaced and the link stays. A replaced file keeps its mode; a new one
 * gets 0666 less the umask.
 *
 * The temporary is ".NAME.tmp-flatride-PID-XXXXXX" (NAME cut to fit a file name), locked (flock) while it is written. A run
 * that was killed leaves it behind; the next fr_atomic_open of the same target removes every
 * such sibling whose writer pid is dead, whose lock is free and which belongs to this user,
 * and nothing else. A write error keeps its errno for the message ("write failed: File too
 * large"); a program should ignore SIGXFSZ so that a file-size limit is such an error.
 */
#ifndef FLATRIDE_FILEIO_H
#define FLATRIDE_FILEIO_H

#include <stddef.h>
#include <stdio.h>

#include "flatride/status.h"

typedef struct fr_atomic fr_atomic;

/* Open a temporary sibling of path for writing. Returns NULL and sets err on failure
 * (missing or read-only directory, ...). */
fr_atomic *fr_atomic_open(const char *path, fr_error *err);
/* The stream to write into (owned by the fr_atomic). */
FILE *fr_atomic_stream(fr_atomic *a);
/* Flush, fsync (FLATRIDE_FSYNC=1), close, rename into place; frees a. On any failure the temporary is removed,
 * the target is untouched and err says why. */
fr_status fr_atomic_commit(fr_atomic *a, fr_error *err);
/* Discard the temporary; frees a. NULL is a no-op. */
void fr_atomic_abort(fr_atomic *a);

/* Atomically replace path with n_bytes of data. */
fr_status fr_file_write_atomic(const char *path, const void *data, size_t n_bytes, fr_error *err);

/* Read a whole file (at most max_bytes) into a NUL-terminated malloc'ed buffer. */
fr_status fr_file_read(const char *path, size_t max_bytes, char **out_data, size_t *out_len,
                       fr_error *err);

/* As fr_file_read for a file flatride reads by itself (a cache entry, a manifest, a template,
 * its own page): never blocks (a FIFO's open would wait for a writer) and anything but a
 * regular file is FR_ERR_INPUT "not a regular file". */
fr_status fr_file_read_regular(const char *path, size_t max_bytes, char **out_data,
                               size_t *out_len, fr_error *err);

/* Create a directory and its parents (mode 0777 less the umask); existing directories are
 * fine. */
fr_status fr_mkdir_p(const char *path, fr_error *err);

/* Remove a directory and everything below it, depth first; symlinks are removed, never
 * followed. Best effort: an entry that cannot be removed is left (its directory with it). */
void fr_remove_tree(const char *dir);

#endif
