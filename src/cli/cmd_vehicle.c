/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride vehicle list | show NAME|FILE | keys [--format text|json] | check FILE. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "cli.h"
#include "commands.h"
#include "flatride/strbuf.h"
#include "flatride/units.h"
#include "flatride/vehicle.h"

static const char usage[] =
    "usage: flatride vehicle list | show NAME|FILE | keys [--format text|json] | check FILE\n"
    "  list        the built-in vehicles\n"
    "  show NAME   a built-in vehicle as an editable INI file\n"
    "  show FILE   a vehicle file normalised: every key it gives or derives, in its units\n"
    "  keys        every key: unit kind, default, meaning (--format json: the same as JSON)\n"
    "  check FILE  load a vehicle (file or built-in): warnings, derived values and which\n"
    "              models it has; exit status 0 when it loads, 1 when it does not";

static const char *key_type_text(const fr_vehicle_key_info *k, char *buf, size_t n)
{
    switch (k->type) {
    case FR_KEY_NUMBER:
        snprintf(buf, n, "%s", fr_unit_kind_name(k->kind));
        break;
    case FR_KEY_LIST:
        snprintf(buf, n, "list of %s", fr_unit_kind_name(k->kind));
        break;
    case FR_KEY_TEXT:
        snprintf(buf, n, "text");
        break;
    case FR_KEY_CHOICE:
        snprintf(buf, n, "%s", k->choices ? k->choices : "choice");
        break;
    case FR_KEY_INTEGER:
        snprintf(buf, n, "integer");
        break;
    }
    return buf;
}

static bool has_range(const fr_vehicle_key_info *k)
{
    return isfinite(k->range.hard_min) || isfinite(k->range.hard_max);
}

/* Columns: key, kind, default, meaning (with its alias and ranges). */
static void keys_text(void)
{
    const char *section = "";
    printf("  %-24s %-22s %-14s %s\n", "KEY", "KIND", "DEFAULT", "MEANING");
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        if (strcmp(section, k->section) != 0) {
            printf("\n[%s]\n", k->section);
            section = k->section;
        }
        char type[96];
        char range[128] = "";
        if (has_range(k)) {
            const char *su = fr_unit_kind_si(k->kind);
            snprintf(range, sizeof range,
                     "; plausible %g to %g%s%s (warning outside), accepted %g to %g%s%s",
                     k->range.soft_min, k->range.soft_max, su[0] ? " " : "", su,
                     k->range.hard_min, k->range.hard_max, su[0] ? " " : "", su);
        }
        printf("  %-24s %-22s %-14s %s%s%s%s\n", k->name, key_type_text(k, type, sizeof type),
               k->default_text && *k->default_text ? k->default_text : "-", k->meaning,
               k->alias ? "; also " : "", k->alias ? k->alias : "", range);
    }
}

static cJSON *range_json(double lo, double hi)
{
    cJSON *r = cJSON_CreateObject();
    if (r && isfinite(lo))
        cJSON_AddNumberToObject(r, "min_si", lo);
    if (r && isfinite(hi))
        cJSON_AddNumberToObject(r, "max_si", hi);
    return r;
}

/* Every key as one JSON array, for scripts and editors (the README's table, machine-read). */
static fr_status keys_json(fr_error *err)
{
    cJSON *all = cJSON_CreateArray();
    bool ok = all != NULL;
    for (size_t i = 0; ok && i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        cJSON *o = cJSON_CreateObject();
        char type[96];
        ok = o && cJSON_AddItemToArray(all, o);
        static const char *const types[] = {[FR_KEY_NUMBER] = "number", [FR_KEY_LIST] = "list",
                                            [FR_KEY_TEXT] = "text", [FR_KEY_CHOICE] = "choice",
                                            [FR_KEY_INTEGER] = "integer"};
        ok = ok && cJSON_AddStringToObject(o, "section", k->section) &&
             cJSON_AddStringToObject(o, "key", k->name) &&
             cJSON_AddStringToObject(o, "type", types[k->type]) &&
             cJSON_AddStringToObject(o, "kind", key_type_text(k, type, sizeof type));
        if (ok && (k->type == FR_KEY_NUMBER || k->type == FR_KEY_LIST))
            ok = cJSON_AddStringToObject(o, "si_unit", fr_unit_kind_si(k->kind)) != NULL;
        if (ok)
            ok = (k->default_text && *k->default_text
                      ? cJSON_AddStringToObject(o, "default", k->default_text)
                      : cJSON_AddNullToObject(o, "default")) != NULL;
        ok = ok && cJSON_AddStringToObject(o, "meaning", k->meaning);
        if (ok && k->alias)
            ok = cJSON_AddStringToObject(o, "alias", k->alias) != NULL;
        if (ok && has_range(k)) {
            cJSON *soft = range_json(k->range.soft_min, k->range.soft_max);
            cJSON *hard = range_json(k->range.hard_min, k->range.hard_max);
            ok = soft && hard && cJSON_AddItemToObject(o, "plausible", soft) &&
                 cJSON_AddItemToObject(o, "accepted", hard);
            if (!ok) {
                cJSON_Delete(soft);
                cJSON_Delete(hard);
            }
        }
    }
    char *text = ok ? cJSON_Print(all) : NULL;
    cJSON_Delete(all);
    if (!text)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    puts(text);
    free(text);
    return FR_OK;
}

/* A built-in as its own commented file; anything else (a user's file) loaded and written
 * back normalised. */
static fr_status show(const char *spec, fr_error *err)
{
    const fr_builtin *b = fr_vehicle_spec_is_file(spec) ? NULL : fr_builtin_find(spec);
    if (b) {
        fputs(b->text, stdout);
        return FR_OK;
    }
    fr_vehicle *v = fr_vehicle_load_spec(spec, err);
    if (!v)
        return err->status;
    fr_strbuf sb = {0};
    fr_status st = fr_vehicle_write_ini(v, &sb, err);
    if (st == FR_OK && sb.failed)
        st = fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    if (st == FR_OK)
        fwrite(fr_strbuf_cstr(&sb), 1, sb.len, stdout);
    fr_strbuf_free(&sb);
    fr_vehicle_destroy(v);
    return st;
}

static void model_line(const char *what, fr_status st, const fr_error *e)
{
    if (st == FR_OK)
        printf("  %-16s yes\n", what);
    else
        printf("  %-16s no: %s\n", what, e->message);
}

static fr_status check(const char *spec, fr_error *err)
{
    fr_vehicle *v = fr_vehicle_load_spec(spec, err);
    if (!v)
        return err->status;
    fr_strbuf warnings = {0};
    size_t n_warn = fr_vehicle_warnings(v, &warnings);
    printf("%s: loads: %s (%s units), %zu warning%s\n", fr_vehicle_source(v),
           fr_vehicle_title(v),
           fr_vehicle_unit_system(v) == FR_UNITS_IMPERIAL ? "imperial" : "si", n_warn,
           n_warn == 1 ? "" : "s");
    if (n_warn)
        fputs(fr_strbuf_cstr(&warnings), stdout);
    fr_strbuf_free(&warnings);
    printf("derived:\n");
    size_t n_derived = 0;
    for (size_t i = 0; i < fr_vehicle_key_count(); i++) {
        const fr_vehicle_key_info *k = fr_vehicle_key_at(i);
        char key[128], value[96];
        snprintf(key, sizeof key, "%s.%s", k->section, k->name);
        if (!fr_vehicle_derived(v, key))
            continue;
        fr_vehicle_format_key(v, key, value, sizeof value);
        printf("  %-32s %s\n", key, value);
        n_derived++;
    }
    if (!n_derived)
        printf("  (none)\n");
    printf("models:\n");
    fr_error e = {0};
    fr_quarter_car q;
    fr_pitch_plane p;
    fr_full_car fc;
    model_line("quarter car", fr_vehicle_quarter_car(v, &q, &e), &e);
    e = (fr_error){0};
    model_line("pitch plane", fr_vehicle_pitch_plane(v, &p, &e), &e);
    e = (fr_error){0};
    model_line("full car", fr_vehicle_full_car(v, &fc, &e), &e);
    fr_vehicle_destroy(v);
    return FR_OK;
}

/* vehicle prints nothing on stderr but errors (warnings of "check" are its output, on
 * stdout), so --quiet is accepted for a script's uniform command line and changes nothing. */
const fr_option fr_cli_vehicle_options[] = {
    {"format", 0, true, false, "text|json  keys: the key list as text (default) or JSON",
     FR_IO_NONE},
    {"quiet", 'q', false, false, "no messages on stderr but errors (vehicle prints none other)",
     FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_vehicle_n_options =
    sizeof fr_cli_vehicle_options / sizeof fr_cli_vehicle_options[0];

int fr_cmd_vehicle(int argc, char **argv)
{
    fr_error err = {0};
    fr_args a;
    if (fr_args_parse(&a, fr_cli_vehicle_options, fr_cli_vehicle_n_options, argc, argv, &err) !=
        FR_OK)
        return fr_cli_fail(&err);
    if (fr_args_has(&a, "help")) {
        puts(usage);
        fr_args_print_options(stdout, fr_cli_vehicle_options, fr_cli_vehicle_n_options);
        return FR_EXIT_OK;
    }
    const char *sub = a.n_positional > 0 ? a.positional[0] : "";
    const char *format = fr_args_value(&a, "format");
    bool keys = !strcmp(sub, "keys") && a.n_positional == 1;
    fr_status st = FR_OK;
    if (format && !(keys && (!strcmp(format, "json") || !strcmp(format, "text")))) {
        st = fr_error_set(&err, FR_ERR_USAGE,
                          "usage: flatride vehicle list | show NAME|FILE | keys [--format "
                          "text|json] | check FILE");
    } else if (!strcmp(sub, "list") && a.n_positional == 1) {
        for (size_t i = 0; i < fr_builtin_count(); i++)
            printf("%-12s %s\n", fr_builtin_at(i)->name, fr_builtin_at(i)->summary);
    } else if (!strcmp(sub, "show") && a.n_positional == 2) {
        st = show(a.positional[1], &err);
    } else if (!strcmp(sub, "check") && a.n_positional == 2) {
        st = check(a.positional[1], &err);
    } else if (keys) {
        if (format && !strcmp(format, "json"))
            st = keys_json(&err);
        else
            keys_text();
    } else {
        st = fr_error_set(&err, FR_ERR_USAGE,
                          "usage: flatride vehicle list | show NAME|FILE | keys [--format "
                          "text|json] | check FILE");
    }
    return st == FR_OK ? FR_EXIT_OK : fr_cli_fail(&err);
}
