/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "cli.h"
#include "flatride/vehicle.h"

int fr_cli_fail(const fr_error *err)
{
    fprintf(stderr, "flatride: %s\n", err->message[0] ? err->message : fr_status_text(err->status));
    return err->status == FR_ERR_USAGE ? FR_EXIT_USAGE : FR_EXIT_FAILURE;
}

static int is_regular_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static bool looks_like_path(const char *spec)
{
    size_t n = strlen(spec);
    return strchr(spec, '/') || (n >= 4 && strcasecmp(spec + n - 4, ".ini") == 0);
}

bool fr_cli_vehicle_is_file(const char *spec)
{
    /* A built-in name means the built-in even when a file of that name lies in the current
     * directory (a stray "jaguar" must not silently replace the course's car); "./jaguar"
     * or "jaguar.ini" name the file. Any other word is a file when one exists. */
    if (looks_like_path(spec))
        return true;
    return !fr_builtin_find(spec) && is_regular_file(spec);
}

fr_vehicle *fr_cli_vehicle(const char *spec, const char *fallback, const char *const *sets,
                           int n_sets, fr_error *err)
{
    const char *name = spec ? spec : (fallback ? fallback : "course");
    fr_vehicle *v = NULL;
    if (fr_cli_vehicle_is_file(name)) {
        v = fr_vehicle_load_file(name, err);
    } else if (fr_builtin_find(name)) {
        v = fr_vehicle_load_builtin(name, err);
    } else {
        char names[512] = "";
        for (size_t i = 0; i < fr_builtin_count(); i++) {
            if (i)
                strncat(names, ", ", sizeof names - strlen(names) - 1);
            strncat(names, fr_builtin_at(i)->name, sizeof names - strlen(names) - 1);
        }
        fr_error_set(err, FR_ERR_USAGE,
                     "-v %s: no such built-in vehicle or file (built-ins: %s)", name, names);
        return NULL;
    }
    if (!v)
        return NULL;
    for (int i = 0; i < n_sets; i++) {
        if (fr_vehicle_set(v, sets[i], err) != FR_OK) {
            fr_vehicle_destroy(v);
            return NULL;
        }
    }
    return v;
}

/* Split a line into words at blanks; single or double quotes group words. */
int fr_cli_split_words(char *line, char **words, int max, const char **problem)
{
    int n = 0;
    char *p = line, *w = line;
    while (*p) {
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '#')
            break;
        if (n == max) {
            *problem = "too many words";
            return -1;
        }
        words[n++] = w;
        while (*p && *p != ' ' && *p != '\t') {
            if (*p == '"' || *p == '\'') {
                char q = *p++;
                while (*p && *p != q)
                    *w++ = *p++;
                if (*p != q) {
                    *problem = "unterminated quote";
                    return -1;
                }
                p++;
            } else {
                *w++ = *p++;
            }
        }
        if (*p)
            p++;
        *w++ = '\0';
    }
    return n;
}

bool fr_cli_wants_help(int argc, char **argv)
{
    return argc == 1 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"));
}
