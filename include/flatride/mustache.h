/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/mustache.h - a Mustache template engine (the official spec without lambdas) and the
 * value tree it renders.
 *
 * The context is a small tree of fr_mval values the caller builds:
 *
 *     fr_mval *root = fr_mval_object();
 *     fr_mval_set_string(root, "title", vehicle_name);      // escaped by {{title}}
 *     fr_mval *figs = fr_mval_list();
 *     fr_mval_set(root, "figures", figs);                   // root owns figs from here
 *     fr_mval_append(figs, fr_mval_number(1.21));           // {{.}} -> "1.21"
 *     fr_mustache_render("page", text, root, &loader, &out, &err);
 *     fr_mval_destroy(root);                                // frees the whole tree
 *
 * Ownership: fr_mval_set() and fr_mval_append() always take ownership of the value they are
 * given, also when they fail (the value is then destroyed), so building code never leaks.
 * Passing NULL (a failed constructor) makes them return FR_ERR_NOMEM; building errors are
 * therefore checked once, on the last call or with fr_mval_failed() on the root.
 *
 * Rendering rules (Mustache spec v1.x): {{name}} HTML-escapes & < > " ' ; {{{name}}} and
 * {{& name}} do not. Numbers print as the shortest decimal that reads back ("1.21", "85"),
 * never depending on the locale. Booleans print "true"/"false"; lists, objects and null print
 * nothing. Falsey for sections: missing, null, false, an empty list and an empty string.
 * Dotted names resolve their first part through the context stack and the rest strictly.
 * Partials are fetched through a loader callback, so the engine knows nothing of files;
 * fr_mustache_dir_loader() is the loader for a templates directory.
 */
#ifndef FLATRIDE_MUSTACHE_H
#define FLATRIDE_MUSTACHE_H

#include <stdbool.h>
#include <stddef.h>

#include "flatride/status.h"
#include "flatride/strbuf.h"

typedef enum fr_mval_kind {
    FR_MVAL_NULL,
    FR_MVAL_BOOL,
    FR_MVAL_NUMBER,
    FR_MVAL_STRING,
    FR_MVAL_LIST,
    FR_MVAL_OBJECT
} fr_mval_kind;

typedef struct fr_mval fr_mval;

/* Constructors return NULL when out of memory. Strings are copied (UTF-8, NUL-terminated;
 * NULL is taken as ""). */
fr_mval *fr_mval_null(void);
fr_mval *fr_mval_bool(bool value);
fr_mval *fr_mval_number(double value);
fr_mval *fr_mval_string(const char *utf8);
fr_mval *fr_mval_stringn(const char *utf8, size_t n_bytes);
fr_mval *fr_mval_list(void);
fr_mval *fr_mval_object(void);
/* A deep copy (NULL when out of memory or v is NULL). */
fr_mval *fr_mval_copy(const fr_mval *v);
void fr_mval_destroy(fr_mval *v); /* the value and everything it owns; NULL is a no-op */

/* Set obj[key] = v (replacing an earlier value of that key; keys keep their first-insertion
 * order). Takes ownership of v in every case. FR_ERR_USAGE if obj is not an object. */
fr_status fr_mval_set(fr_mval *obj, const char *key, fr_mval *v);
/* Append v to list. Takes ownership of v in every case. FR_ERR_USAGE if list is not a list. */
fr_status fr_mval_append(fr_mval *list, fr_mval *v);

/* Shorthands for fr_mval_set(obj, key, fr_mval_<kind>(...)). */
fr_status fr_mval_set_string(fr_mval *obj, const char *key, const char *utf8);
fr_status fr_mval_set_number(fr_mval *obj, const char *key, double value);
fr_status fr_mval_set_bool(fr_mval *obj, const char *key, bool value);
/* A formatted string (printf; numbers in it must come from flatride/numfmt.h, not %f). */
fr_status fr_mval_set_stringf(fr_mval *obj, const char *key, const char *fmt, ...) FR_PRINTF(3, 4);

/* True when any set/append on this value (or a value it owns) failed. */
bool fr_mval_failed(const fr_mval *v);

fr_mval_kind fr_mval_kind_of(const fr_mval *v);
/* obj[key] or NULL (not an object / no such key). */
const fr_mval *fr_mval_get(const fr_mval *obj, const char *key);
size_t fr_mval_length(const fr_mval *list); /* items of a list, keys of an object, else 0 */
const fr_mval *fr_mval_item(const fr_mval *list, size_t i); /* NULL when out of range */
const char *fr_mval_str(const fr_mval *v);  /* string content or NULL */
double fr_mval_num(const fr_mval *v);       /* number (bool: 0/1), else 0 */

/* Partial loader: fill *text_out with a malloc'ed NUL-terminated template (the engine frees
 * it). Return FR_ERR_NOT_FOUND for an unknown partial (the spec renders it as nothing); any
 * other failure status aborts the render with the loader's message in err. */
typedef fr_status (*fr_mustache_load_fn)(void *user, const char *name, char **text_out,
                                         fr_error *err);

typedef struct fr_mustache_loader {
    fr_mustache_load_fn load; /* NULL: no partials (every partial renders as nothing) */
    void *user;               /* passed to load */
} fr_mustache_loader;

enum {
    FR_MUSTACHE_MAX_DEPTH = 64,                   /* nested partials (recursion guard) */
    FR_MUSTACHE_MAX_NESTING = 256,                /* nested sections within one template */
    FR_MUSTACHE_MAX_OUTPUT = 64 * 1024 * 1024     /* bytes of output */
};

/* Render template_text (named template_name in messages) with context into out (appended).
 * loader may be NULL. Errors: FR_ERR_TEMPLATE "name:line: problem" (unclosed section,
 * mismatched close tag, bad delimiter, unclosed tag, empty tag name), FR_ERR_LIMIT, a loader's
 * status, FR_ERR_NOMEM. On failure out may hold a partial render: discard it. */
fr_status fr_mustache_render(const char *template_name, const char *template_text,
                             const fr_mval *context, const fr_mustache_loader *loader,
                             fr_strbuf *out, fr_error *err);

/* Check a template's syntax without rendering it (partials are not followed). */
fr_status fr_mustache_check(const char *template_name, const char *template_text, fr_error *err);

/* Loader for a templates directory: user is the directory path (const char *). A name maps to
 * DIR/NAME.mustache. Names must be relative, made of [A-Za-z0-9_.-/], with no empty, "." or
 * ".." component, and must resolve (after symlinks) inside DIR: anything else is FR_ERR_INPUT
 * ("partial 'x' leaves the templates directory"). A missing file is FR_ERR_NOT_FOUND. */
fr_status fr_mustache_dir_loader(void *user, const char *name, char **text_out, fr_error *err);

/* Load DIR/NAME.mustache with the rules above and render it; partials come from DIR too.
 * Unlike the spec's default, a missing template or partial is an error here (a typo in a
 * project template must not silently drop a section). */
fr_status fr_mustache_render_dir(const char *templates_dir, const char *name,
                                 const fr_mval *context, fr_strbuf *out, fr_error *err);

#endif
