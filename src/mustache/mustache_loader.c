/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Templates from a directory: names are checked so that no partial can leave the directory. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "flatride/fileio.h"
#include "flatride/utf8.h"
#include "flatride/mustache.h"

enum { TEMPLATE_MAX_BYTES = 4 * 1024 * 1024 };

/* Only plain relative names: [A-Za-z0-9_.-] components separated by '/', none empty, "." or "..". */
static bool name_is_plain(const char *name)
{
    if (!name || !name[0] || name[0] == '/' || strlen(name) > 200)
        return false;
    const char *comp = name;
    for (const char *p = name;; p++) {
        if (*p == '/' || *p == '\0') {
            size_t n = (size_t)(p - comp);
            if (n == 0 || (n == 1 && comp[0] == '.') || (n == 2 && comp[0] == '.' && comp[1] == '.'))
                return false;
            if (*p == '\0')
                return true;
            comp = p + 1;
            continue;
        }
        char c = *p;
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.'))
            return false;
    }
}

fr_status fr_mustache_dir_loader(void *user, const char *name, char **text_out, fr_error *err)
{
    const char *dir = user;
    *text_out = NULL;
    if (!dir)
        return fr_error_set(err, FR_ERR_USAGE, "template loader: no templates directory");
    if (!name_is_plain(name))
        return fr_error_set(err, FR_ERR_INPUT,
                            "partial '%s' leaves the templates directory (names are relative, "
                            "[A-Za-z0-9_.-/], no '..')", name ? name : "");
    char path[PATH_MAX];
    if ((size_t)snprintf(path, sizeof path, "%s/%s.mustache", dir, name) >= sizeof path)
        return fr_error_set(err, FR_ERR_INPUT, "partial '%s': path too long", name);
    char real_dir[PATH_MAX], real_file[PATH_MAX];
    if (!realpath(dir, real_dir))
        return fr_error_set(err, FR_ERR_IO, "%s: templates directory: %s", dir, strerror(errno));
    if (!realpath(path, real_file)) {
        if (errno == ENOENT)
            return fr_error_set(err, FR_ERR_NOT_FOUND, "%s: no such template", path);
        return fr_error_set(err, FR_ERR_IO, "%s: %s", path, strerror(errno));
    }
    size_t n = strlen(real_dir);
    if (strncmp(real_file, real_dir, n) != 0 || (real_file[n] != '/' && n > 1))
        return fr_error_set(err, FR_ERR_INPUT,
                            "partial '%s' leaves the templates directory (%s resolves to %s)",
                            name, path, real_file);
    struct stat sb;
    if (stat(real_file, &sb) != 0 || !S_ISREG(sb.st_mode))
        return fr_error_set(err, FR_ERR_INPUT, "%s: not a regular file", path);
    size_t len = 0;
    fr_status st = fr_file_read_regular(real_file, TEMPLATE_MAX_BYTES, text_out, &len, err);
    if (st != FR_OK)
        return st;
    /* A template is text like a vehicle file: what it holds goes into the page verbatim. */
    int line;
    uint32_t cp;
    fr_text_fault fault;
    size_t at = fr_text_find_fault_in_lines(*text_out, len, &line, &cp, &fault);
    if (at < len) {
        char what[64];
        fr_text_fault_describe(*text_out, at, fault, cp, what, sizeof what);
        free(*text_out);
        *text_out = NULL;
        return fr_error_set_at(err, FR_ERR_INPUT, path, line, "%s: not a text template", what);
    }
    return FR_OK;
}

/* The directory loader, but a missing partial is an error. */
static fr_status strict_loader(void *user, const char *name, char **text_out, fr_error *err)
{
    fr_status st = fr_mustache_dir_loader(user, name, text_out, err);
    if (st == FR_ERR_NOT_FOUND) {
        fr_error e = {0};
        fr_error_set(&e, FR_ERR_INPUT, "%s", err ? err->message : "partial not found");
        if (err)
            *err = e;
        return FR_ERR_INPUT;
    }
    return st;
}

fr_status fr_mustache_render_dir(const char *templates_dir, const char *name,
                                 const fr_mval *context, fr_strbuf *out, fr_error *err)
{
    char *text = NULL;
    fr_status st = strict_loader((void *)templates_dir, name, &text, err);
    if (st != FR_OK)
        return st;
    char label[256];
    snprintf(label, sizeof label, "%s.mustache", name);
    fr_mustache_loader loader = {strict_loader, (void *)templates_dir};
    st = fr_mustache_render(label, text, context, &loader, out, err);
    free(text);
    return st;
}
