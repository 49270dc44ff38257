/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading vehicle files with libinih, and --set overrides.
 *
 * inih (Debian's build) does not pass line numbers to the handler, so the text is fed through
 * our own line reader, which counts lines, strips indentation (so that inih never treats a line
 * as the continuation of the previous value), notices section headers, and refuses lines
 * longer than inih's buffer instead of letting them be split. */
#include <ctype.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/display_units.h"
#include "flatride/fileio.h"
#include "flatride/utf8.h"
#include "flatride/spell.h"
#include "vehicle_private.h"

enum { MAX_FILE_BYTES = 1 << 20, MAX_LINE_CHARS = INI_MAX_LINE - 2 };

typedef struct parse_state {
    fr_vehicle *v;
    const char *text;
    size_t len, pos;
    int line;           /* number of the line last handed to inih */
    size_t n_keys;
    fr_error err;       /* first problem found by the reader or the handler */
    int err_line;
} parse_state;

static bool failed(const parse_state *ps)
{
    return ps->err.status != FR_OK;
}

static int report(parse_state *ps, int line, const char *fmt, ...) FR_PRINTF(3, 4);
static int report(parse_state *ps, int line, const char *fmt, ...)
{
    if (failed(ps))
        return 0;
    char msg[FR_ERROR_MESSAGE_MAX - 200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fr_error_set_at(&ps->err, FR_ERR_INPUT, ps->v->source, line, "%s", msg);
    ps->err_line = line;
    return 0;
}

static void lower_copy(const char *in, char *out, size_t n)
{
    size_t i = 0;
    for (; in[i] && i + 1 < n; i++)
        out[i] = (char)tolower((unsigned char)in[i]);
    out[i] = '\0';
}

static const char *nearest_section(const char *name)
{
    const char *best = NULL;
    size_t best_d = 3;
    for (int i = 0; fr_vehicle_sections[i]; i++) {
        size_t d = fr_edit_distance(name, fr_vehicle_sections[i]);
        if (d < best_d)
            best_d = d, best = fr_vehicle_sections[i];
    }
    return best;
}

/* Nearest key of a section (names and aliases), or NULL when nothing is close. */
static const char *nearest_key(const char *section, const char *name)
{
    const char *best = NULL;
    size_t limit = fr_spell_limit(name), best_d = limit + 1;
    for (size_t i = 0; i < fr_key_def_count(); i++) {
        const fr_vehicle_key_info *k = &fr_key_def_at(i)->info;
        if (strcmp(k->section, section) != 0)
            continue;
        const char *cands[2] = {k->name, k->alias};
        for (int c = 0; c < 2; c++) {
            if (!cands[c])
                continue;
            size_t d = fr_edit_distance(name, cands[c]);
            /* a prefix ("unsprung" for "unsprung_mass") is as good as a near miss */
            if (strlen(name) >= 4 && strncmp(cands[c], name, strlen(name)) == 0 && d > 1)
                d = 1;
            if (d < best_d)
                best_d = d, best = cands[c];
        }
    }
    return best_d <= limit ? best : NULL;
}

/* "[front], [rear]" when the key exists in other sections; "" otherwise. */
static void other_sections(const char *section, const char *name, char *out, size_t n)
{
    out[0] = '\0';
    size_t used = 0;
    for (int s = 0; fr_vehicle_sections[s]; s++) {
        const char *sec = fr_vehicle_sections[s];
        if (strcmp(sec, section) == 0 || fr_key_def_find(sec, name) == (size_t)-1)
            continue;
        used += (size_t)snprintf(out + used, used < n ? n - used : 0, "%s[%s]",
                                 used ? " or " : "", sec);
    }
}

static void note_section(parse_state *ps, const char *line)
{
    const char *close = strchr(line, ']');
    if (!close)
        return; /* inih reports the syntax error */
    char name[64];
    size_t n = (size_t)(close - line - 1);
    if (n >= sizeof name)
        n = sizeof name - 1;
    memcpy(name, line + 1, n);
    name[n] = '\0';
    char low[64];
    lower_copy(name, low, sizeof low);
    /* trim blanks inside the brackets as inih does */
    char *s = low;
    while (*s == ' ' || *s == '\t')
        s++;
    size_t l = strlen(s);
    while (l > 0 && (s[l - 1] == ' ' || s[l - 1] == '\t'))
        s[--l] = '\0';
    for (int i = 0; fr_vehicle_sections[i]; i++)
        if (strcmp(fr_vehicle_sections[i], s) == 0) {
            if (ps->v->section_line[i] == 0)
                ps->v->section_line[i] = ps->line;
            return;
        }
    const char *near = nearest_section(s);
    if (near)
        report(ps, ps->line, "unknown section [%s] (did you mean [%s]?)", s, near);
    else
        report(ps, ps->line,
               "unknown section [%s] (sections: vehicle, body, front, rear, quarter, geometry, "
               "study)",
               s);
}

/* inih line reader over the in-memory text. */
static char *read_line(char *str, int num, void *stream)
{
    parse_state *ps = stream;
    if (ps->pos >= ps->len)
        return NULL;
    const char *start = ps->text + ps->pos;
    const char *nl = memchr(start, '\n', ps->len - ps->pos);
    size_t line_len = nl ? (size_t)(nl - start) : ps->len - ps->pos;
    ps->pos += line_len + (nl ? 1 : 0);
    ps->line++;
    size_t skip = 0;
    while (skip < line_len && (start[skip] == ' ' || start[skip] == '\t'))
        skip++;
    size_t keep = line_len - skip;
    if (keep > 0 && start[skip + keep - 1] == '\r')
        keep--;
    if (keep > (size_t)MAX_LINE_CHARS || keep + 2 > (size_t)num) {
        report(ps, ps->line, "line is too long (%zu characters; at most %d)", keep,
               MAX_LINE_CHARS);
        keep = 0;
    }
    memcpy(str, start + skip, keep);
    str[keep] = '\n';
    str[keep + 1] = '\0';
    if (keep > 0 && str[0] == '[') {
        str[keep] = '\0';
        note_section(ps, str);
        str[keep] = '\n';
    }
    return str;
}

/* Trimmed value text as stored for write_ini; numbers lose a trailing " # comment". */
static void raw_value(const fr_key_def *k, const char *value, char *out, size_t n)
{
    while (*value == ' ' || *value == '\t')
        value++;
    snprintf(out, n, "%s", value);
    if (k->info.type != FR_KEY_TEXT) {
        char *h = strchr(out, '#');
        if (h && (h == out || h[-1] == ' ' || h[-1] == '\t'))
            *h = '\0';
    }
    size_t l = strlen(out);
    while (l > 0 && (out[l - 1] == ' ' || out[l - 1] == '\t' || out[l - 1] == '\r'))
        out[--l] = '\0';
}

/* Store a parsed value into slot i as given. */
static fr_status store(fr_vehicle *v, size_t i, fr_slot *parsed, const char *raw, int line,
                       bool via_alias)
{
    fr_slot *s = &v->slots[i];
    char *r = malloc(strlen(raw) + 1);
    if (!r) {
        fr_slot_clear(parsed);
        return FR_ERR_NOMEM;
    }
    strcpy(r, raw);
    fr_slot_clear(s);
    *s = *parsed;
    s->given = true;
    s->derived = false;
    s->line = line;
    s->via_alias = via_alias;
    s->raw = r;
    return FR_OK;
}

static int handle(void *user, const char *section, const char *name, const char *value)
{
    parse_state *ps = user;
    if (failed(ps))
        return 0;
    int line = ps->line;
    char sec[64], key[64];
    lower_copy(section, sec, sizeof sec);
    lower_copy(name, key, sizeof key);
    if (sec[0] == '\0')
        return report(ps, line, "key '%s' is outside a section (start the file with [vehicle])",
                      key);
    if (!fr_section_known(sec))
        return 0; /* reported by the reader */
    size_t i = fr_key_def_find(sec, key);
    if (i == (size_t)-1) {
        char others[128];
        other_sections(sec, key, others, sizeof others);
        const char *near = nearest_key(sec, key);
        if (others[0] && near)
            return report(ps, line, "unknown key '%s' in [%s] (did you mean '%s'? '%s' is a "
                          "key of %s)", key, sec, near, key, others);
        if (others[0])
            return report(ps, line, "unknown key '%s' in [%s] (it belongs in %s)", key, sec,
                          others);
        if (near)
            return report(ps, line, "unknown key '%s' in [%s] (did you mean '%s'?)", key, sec,
                          near);
        const char *far = NULL;
        size_t far_d = 99;
        for (int o = 0; fr_vehicle_sections[o]; o++) {
            const char *cand = nearest_key(fr_vehicle_sections[o], key);
            size_t d = cand ? fr_edit_distance(cand, key) : 99;
            if (cand && d < far_d)
                far_d = d, far = cand;
        }
        if (far) {
            other_sections(sec, far, others, sizeof others);
            return report(ps, line, "unknown key '%s' in [%s] (did you mean '%s' in %s?)", key,
                          sec, far, others);
        }
        return report(ps, line, "unknown key '%s' in [%s] (see `flatride vehicle keys`)", key,
                      sec);
    }
    const fr_key_def *k = fr_key_def_at(i);
    bool via_alias = k->info.alias && strcmp(key, k->info.alias) == 0;
    const fr_slot *s = &ps->v->slots[i];
    if (s->given) {
        const char *first = s->via_alias ? k->info.alias : k->info.name;
        if (strcmp(first, key) == 0)
            return report(ps, line, "duplicate key '%s' in [%s] (first given on line %d)", key,
                          sec, s->line);
        return report(ps, line, "'%s' and '%s' in [%s] are the same quantity (first given on "
                      "line %d); give one of them", first, key, sec, s->line);
    }
    fr_slot parsed;
    fr_error e;
    fr_error_clear(&e);
    if (fr_vehicle_parse_value(k, value, &parsed, &e) != FR_OK)
        return report(ps, line, "%s %s", key, e.message);
    char raw[512];
    raw_value(k, value, raw, sizeof raw);
    if (store(ps->v, i, &parsed, raw, line, via_alias) != FR_OK)
        return report(ps, line, "out of memory");
    ps->n_keys++;
    return 1;
}

/* Refuse binary data and invalid UTF-8 before inih sees it: the same strict check as every
 * text value gets (flatride/utf8.h), with line ends allowed. */
static bool check_text(parse_state *ps)
{
    int line;
    uint32_t cp;
    fr_text_fault fault;
    size_t at = fr_text_find_fault_in_lines(ps->text, ps->len, &line, &cp, &fault);
    if (at == ps->len)
        return true;
    char what[64];
    fr_text_fault_describe(ps->text, at, fault, cp, what, sizeof what);
    if (fault == FR_TEXT_CONTROL && cp < 0x20)
        report(ps, line, "binary data (byte 0x%02x): not a vehicle file", (unsigned)cp);
    else
        report(ps, line, "%s: not a text vehicle file", what);
    return false;
}

fr_vehicle *fr_vehicle_parse(const char *text, size_t len, const char *source_name,
                             fr_error *err)
{
    fr_vehicle *v = fr_vehicle_new_(source_name);
    if (!v) {
        fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        return NULL;
    }
    parse_state ps = {.v = v, .text = text ? text : "", .len = text ? len : 0};
    fr_error_clear(&ps.err);
    /* A UTF-8 byte order mark is allowed (inih skips it too). */
    if (ps.len >= 3 && memcmp(ps.text, "\xEF\xBB\xBF", 3) == 0) {
        ps.text += 3;
        ps.len -= 3;
    }
    int ret = 0;
    if (check_text(&ps))
        ret = ini_parse_stream(read_line, &ps, handle, &ps);
    if (ret > 0 && (!failed(&ps) || ret < ps.err_line)) {
        fr_error_clear(&ps.err);
        report(&ps, ret, "expected 'key = value' or '[section]'");
    } else if (ret < 0 && !failed(&ps)) {
        fr_error_set(&ps.err, FR_ERR_NOMEM, "%s: out of memory", v->source);
    }
    if (!failed(&ps) && ps.n_keys == 0)
        fr_error_set_at(&ps.err, FR_ERR_INPUT, v->source, 0,
                        "empty vehicle file (no keys; see `flatride vehicle keys`)");
    if (!failed(&ps))
        fr_vehicle_finalize(v, &ps.err);
    if (failed(&ps)) {
        fr_error_set(err, ps.err.status, "%s", ps.err.message);
        fr_vehicle_destroy(v);
        return NULL;
    }
    return v;
}

fr_vehicle *fr_vehicle_load_file(const char *path, fr_error *err)
{
    char *data = NULL;
    size_t len = 0;
    if (fr_file_read(path, MAX_FILE_BYTES, &data, &len, err) != FR_OK)
        return NULL;
    fr_vehicle *v = fr_vehicle_parse(data, len, path, err);
    free(data);
    return v;
}

fr_vehicle *fr_vehicle_load_builtin(const char *name, fr_error *err)
{
    const fr_builtin *b = fr_builtin_find(name);
    if (!b) {
        char names[256] = "";
        size_t used = 0;
        for (size_t i = 0; i < fr_builtin_count() && used < sizeof names; i++)
            used += (size_t)snprintf(names + used, sizeof names - used, "%s%s", i ? ", " : "",
                                     fr_builtin_at(i)->name);
        fr_error_set(err, FR_ERR_NOT_FOUND, "no built-in vehicle '%s' (built-ins: %s)",
                     name ? name : "", names);
        return NULL;
    }
    char source[64];
    snprintf(source, sizeof source, "builtin:%s", b->name);
    return fr_vehicle_parse(b->text, strlen(b->text), source, err);
}

/* ---- --set ---- */

/* Keys an override replaces: setting `key` in `sec` drops the given keys that would
 * contradict it (the override wins). */
static void drop_contradicting(fr_vehicle *v, const char *sec, const char *key)
{
    static const char *const pairs[][3] = {
        /* section ("*" = front and rear), set key, dropped key */
        {"*", "damping_ratio", "damper"},
        {"*", "damper", "damping_ratio"},
        {"quarter", "damping_ratio", "damping"},
        {"quarter", "damping", "damping_ratio"},
        {"body", "pitch_inertia", "dynamic_index"},
        {"body", "dynamic_index", "pitch_inertia"},
        {"*", "spring_rate", "ride_rate"},
    };
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        bool sec_ok = strcmp(pairs[i][0], sec) == 0 ||
                      (pairs[i][0][0] == '*' && (strcmp(sec, "front") == 0 || strcmp(sec, "rear") == 0));
        if (!sec_ok || strcmp(pairs[i][1], key) != 0)
            continue;
        fr_slot *s = fr_vehicle_slot(v, sec, pairs[i][2]);
        if (s)
            s->given = false;
    }
    fr_slot *wb = fr_vehicle_slot(v, "body", "wheelbase");
    fr_slot *lf = fr_vehicle_slot(v, "body", "cg_to_front");
    fr_slot *lr = fr_vehicle_slot(v, "body", "cg_to_rear");
    if (strcmp(sec, "body") == 0) {
        /* keep lf + lr = wheelbase: the other distance follows the one set */
        if (strcmp(key, "cg_to_front") == 0 && wb->given)
            lr->given = false;
        else if (strcmp(key, "cg_to_rear") == 0 && wb->given)
            lf->given = false;
        else if (strcmp(key, "wheelbase") == 0 && lf->given && lr->given)
            lr->given = false;
    }
    if (strcmp(key, "ride_rate") == 0) {
        fr_slot *ks = fr_vehicle_slot(v, sec, "spring_rate");
        if (ks && ks->given)
            ks->given = false;
    }
}

static void trim(char *s)
{
    char *p = s;
    while (*p == ' ' || *p == '\t')
        p++;
    memmove(s, p, strlen(p) + 1);
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
}

/* The keys a --set of `key` (lower case, "section.key" or bare) lands on for this vehicle:
 * one section.key, or every section where a bare key applies. *name_out points into key. */
static fr_status set_targets(const fr_vehicle *v, char *key, size_t targets[8], size_t *n_out,
                             const char **name_out, fr_error *err)
{
    size_t nt = 0;
    const char *name = key;
    char *dot = strchr(key, '.');
    if (dot) {
        *dot = '\0';
        name = dot + 1;
        if (!fr_section_known(key)) {
            const char *near = nearest_section(key);
            return fr_error_set(err, FR_ERR_INPUT, "--set: unknown section [%s]%s%s%s", key,
                                near ? " (did you mean [" : "", near ? near : "",
                                near ? "]?)" : "");
        }
        size_t i = fr_key_def_find(key, name);
        if (i == (size_t)-1) {
            const char *near = nearest_key(key, name);
            return fr_error_set(err, FR_ERR_INPUT, "--set: unknown key '%s' in [%s]%s%s%s", name,
                                key, near ? " (did you mean '" : "", near ? near : "",
                                near ? "'?)" : "");
        }
        targets[nt++] = i;
    } else {
        size_t all[8], na = 0, pres[8], np = 0;
        for (size_t i = 0; i < fr_key_def_count() && na < 8; i++) {
            const fr_vehicle_key_info *k = &fr_key_def_at(i)->info;
            if (strcmp(k->name, name) != 0 && !(k->alias && strcmp(k->alias, name) == 0))
                continue;
            all[na++] = i;
            if (v->slots[i].given || v->slots[i].derived)
                pres[np++] = i;
        }
        if (na == 0) {
            const char *best = NULL, *best_sec = NULL;
            size_t best_d = strlen(name) / 3 + 3;
            for (int s = 0; fr_vehicle_sections[s]; s++) {
                const char *near = nearest_key(fr_vehicle_sections[s], name);
                size_t d = near ? fr_edit_distance(near, name) : 99;
                if (near && d < best_d)
                    best_d = d, best = near, best_sec = fr_vehicle_sections[s];
            }
            if (best)
                return fr_error_set(err, FR_ERR_INPUT,
                                    "--set: unknown key '%s' (did you mean '%s.%s'?)", name,
                                    best_sec, best);
            return fr_error_set(err, FR_ERR_INPUT,
                                "--set: unknown key '%s' (see `flatride vehicle keys`)", name);
        }
        if (na == 1) {
            targets[nt++] = all[0];
        } else if (np > 0) {
            memcpy(targets, pres, np * sizeof *pres);
            nt = np;
        } else if (fr_key_def_at(all[0])->default_value) {
            memcpy(targets, all, na * sizeof *all);
            nt = na;
        } else {
            char opts[256] = "";
            size_t used = 0;
            for (size_t j = 0; j < na; j++)
                used += (size_t)snprintf(opts + used, sizeof opts - used, "%s%s.%s",
                                         j ? ", " : "", fr_key_def_at(all[j])->info.section, name);
            return fr_error_set(err, FR_ERR_INPUT, "--set: '%s' is ambiguous; write one of %s",
                                name, opts);
        }
    }

    *n_out = nt;
    *name_out = name;
    return FR_OK;
}

fr_status fr_vehicle_set(fr_vehicle *v, const char *assignment, fr_error *err)
{
    char buf[512];
    if (!assignment)
        return fr_error_set(err, FR_ERR_INPUT, "--set: expected key=value");
    if (strlen(assignment) >= sizeof buf)
        return fr_error_set(err, FR_ERR_INPUT,
                            "--set: %zu characters is too long (at most %zu for key=value)",
                            strlen(assignment), sizeof buf - 1);
    /* The same check a vehicle file gets, before any of it is echoed in a message. */
    size_t bad_at;
    char what[64];
    if (fr_text_first_fault(assignment, strlen(assignment), &bad_at, what, sizeof what))
        return fr_error_set(err, FR_ERR_INPUT, "--set: %s at byte %zu; text must be UTF-8 "
                            "without control characters", what, bad_at + 1);
    snprintf(buf, sizeof buf, "%s", assignment);
    char *eq = strchr(buf, '=');
    if (!eq)
        return fr_error_set(err, FR_ERR_INPUT, "--set: expected key=value, got '%s'", assignment);
    *eq = '\0';
    char *value = eq + 1;
    trim(buf);
    trim(value);
    char key[128];
    if (strlen(buf) >= sizeof key)
        return fr_error_set(err, FR_ERR_INPUT,
                            "--set: a key of %zu characters is too long (at most %zu)",
                            strlen(buf), sizeof key - 1);
    lower_copy(buf, key, sizeof key);

    size_t targets[8];
    size_t nt = 0;
    const char *name = key;
    if (set_targets(v, key, targets, &nt, &name, err) != FR_OK)
        return err->status;

    fr_vehicle *c = fr_vehicle_clone(v);
    if (!c)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t t = 0; t < nt; t++) {
        const fr_key_def *k = fr_key_def_at(targets[t]);
        fr_slot parsed;
        fr_error e;
        fr_error_clear(&e);
        if (fr_vehicle_parse_value(k, value, &parsed, &e) != FR_OK) {
            fr_vehicle_destroy(c);
            return fr_error_set(err, e.status, "--set: %s.%s %s", k->info.section, name,
                                e.message);
        }
        bool via_alias = k->info.alias && strcmp(name, k->info.alias) == 0;
        char raw[512];
        raw_value(k, value, raw, sizeof raw);
        drop_contradicting(c, k->info.section, k->info.name);
        if (store(c, targets[t], &parsed, raw, 0, via_alias) != FR_OK) {
            fr_vehicle_destroy(c);
            return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
        }
    }
    fr_error e;
    fr_error_clear(&e);
    if (fr_vehicle_finalize_at(c, "--set", &e) != FR_OK) {
        fr_vehicle_destroy(c);
        return fr_error_set(err, e.status, "%s", e.message);
    }
    /* commit: swap the slot arrays */
    fr_slot *old = v->slots;
    v->slots = c->slots;
    c->slots = old;
    fr_vehicle_destroy(c);
    return FR_OK;
}

fr_status fr_vehicle_set_si(fr_vehicle *v, const char *key, double si_value,
                            const fr_unit *unit, const char *written, fr_error *err)
{
    char low[128];
    if (!key || !written || strlen(key) >= sizeof low)
        return fr_error_set(err, FR_ERR_INPUT, "--set: expected a key");
    lower_copy(key, low, sizeof low);
    trim(low);
    size_t targets[8], nt = 0;
    const char *name = low;
    if (set_targets(v, low, targets, &nt, &name, err) != FR_OK)
        return err->status;
    for (size_t t = 0; t < nt; t++)
        if (fr_key_def_at(targets[t])->info.type != FR_KEY_NUMBER) {
            char assignment[512];
            snprintf(assignment, sizeof assignment, "%s=%s", key, written);
            return fr_vehicle_set(v, assignment, err);
        }
    /* which slots were given before: a key the set gives up must go back to its default */
    bool *was_given = malloc(v->n_slots * sizeof *was_given);
    if (!was_given)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < v->n_slots; i++)
        was_given[i] = v->slots[i].given;
    fr_status st = FR_OK;
    for (size_t t = 0; st == FR_OK && t < nt; t++) {
        const fr_key_def *k = fr_key_def_at(targets[t]);
        fr_error e;
        fr_error_clear(&e);
        if (fr_vehicle_check_number(k, written, si_value, &e) != FR_OK) {
            st = fr_error_set(err, e.status, "--set: %s.%s %s", k->info.section, name,
                              e.message);
            break;
        }
        fr_slot parsed = {.value = si_value, .unit = unit};
        char raw[512];
        raw_value(k, written, raw, sizeof raw);
        drop_contradicting(v, k->info.section, k->info.name);
        bool via_alias = k->info.alias && strcmp(name, k->info.alias) == 0;
        if (store(v, targets[t], &parsed, raw, 0, via_alias) != FR_OK)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    }
    /* every other slot that is not given holds its default already (v is finalized) */
    for (size_t i = 0; st == FR_OK && i < v->n_slots; i++)
        if (!v->slots[i].given && (v->slots[i].derived || was_given[i]) &&
            fr_vehicle_slot_restore_default(v, i) != FR_OK)
            st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    free(was_given);
    if (st == FR_OK && fr_vehicle_unit_system(v) == FR_UNITS_SI &&
        fr_vehicle_apply_si_defaults(v) != FR_OK)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (st != FR_OK)
        return st;
    fr_error e;
    fr_error_clear(&e);
    if (fr_vehicle_check_derive(v, "--set", &e) != FR_OK)
        return fr_error_set(err, e.status, "%s", e.message);
    return FR_OK;
}

fr_status fr_vehicle_set_target_of(const fr_vehicle *v, const char *key,
                                   fr_vehicle_set_target *out, fr_error *err)
{
    memset(out, 0, sizeof *out);
    char low[128];
    if (!key || strlen(key) >= sizeof low)
        return fr_error_set(err, FR_ERR_INPUT, "--set: expected a key");
    lower_copy(key, low, sizeof low);
    trim(low);
    size_t targets[8];
    size_t nt = 0;
    const char *name = low;
    if (set_targets(v, low, targets, &nt, &name, err) != FR_OK)
        return err->status;
    const fr_key_def *k = fr_key_def_at(targets[0]);
    const fr_slot *s = &v->slots[targets[0]];
    snprintf(out->key, sizeof out->key, "%s.%s", k->info.section, k->info.name);
    out->n_keys = nt;
    out->info = &k->info;
    out->present = s->given || s->derived;
    out->si_value = s->value;
    if (k->info.type == FR_KEY_NUMBER || k->info.type == FR_KEY_LIST)
        out->unit = s->given && s->unit ? s->unit
                                        : fr_unit_display(k->info.kind, fr_vehicle_unit_system(v));
    return FR_OK;
}
