/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fr_vehicle: storage, derived values, consistency checks and access (flatride/vehicle.h).
 * Reading files is in vehicle_parse.c; value syntax in vehicle_value.c. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/damping.h"
#include "flatride/display_units.h"
#include "flatride/numfmt.h"
#include "vehicle_private.h"

fr_vehicle *fr_vehicle_new_(const char *source)
{
    fr_vehicle *v = calloc(1, sizeof *v);
    if (!v)
        return NULL;
    v->n_slots = fr_key_def_count();
    v->slots = calloc(v->n_slots, sizeof *v->slots);
    v->source = fr_str_dup(source ? source : "(vehicle)");
    if (!v->slots || !v->source || fr_vehicle_reset_defaults(v) != FR_OK) {
        fr_vehicle_destroy(v);
        return NULL;
    }
    return v;
}

void fr_vehicle_destroy(fr_vehicle *v)
{
    if (!v)
        return;
    if (v->slots)
        for (size_t i = 0; i < v->n_slots; i++)
            fr_slot_clear(&v->slots[i]);
    free(v->slots);
    free(v->source);
    free(v);
}

static bool copy_slot(fr_slot *d, const fr_slot *s)
{
    *d = *s;
    d->raw = NULL;
    d->list = NULL;
    d->text = NULL;
    if (s->raw && !(d->raw = fr_str_dup(s->raw)))
        return false;
    if (s->text && !(d->text = fr_str_dup(s->text)))
        return false;
    if (s->list) {
        d->list = malloc(s->n_list * sizeof *d->list);
        if (!d->list)
            return false;
        memcpy(d->list, s->list, s->n_list * sizeof *d->list);
    }
    return true;
}

fr_vehicle *fr_vehicle_clone(const fr_vehicle *v)
{
    if (!v)
        return NULL;
    fr_vehicle *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->n_slots = v->n_slots;
    c->slots = calloc(v->n_slots, sizeof *c->slots);
    c->source = fr_str_dup(v->source);
    memcpy(c->section_line, v->section_line, sizeof c->section_line);
    bool ok = c->slots && c->source;
    for (size_t i = 0; ok && i < v->n_slots; i++)
        ok = copy_slot(&c->slots[i], &v->slots[i]);
    if (!ok) {
        fr_vehicle_destroy(c);
        return NULL;
    }
    return c;
}

fr_slot *fr_vehicle_slot(const fr_vehicle *v, const char *section, const char *name)
{
    size_t i = fr_key_def_find(section, name);
    return i == (size_t)-1 ? NULL : &v->slots[i];
}

/* The key table's SI defaults (si_default_value) for keys the file did not give. */
fr_status fr_vehicle_apply_si_defaults(fr_vehicle *v)
{
    for (size_t at = 0; at < fr_key_def_count(); at++) {
        const fr_key_def *k = fr_key_def_at(at);
        fr_slot *s = fr_vehicle_slot(v, k->info.section, k->info.name);
        if (!k->si_default_value || !s || s->given || s->derived)
            continue;
        fr_status st = fr_slot_set_si_default(k, s);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

fr_status fr_vehicle_reset_defaults(fr_vehicle *v)
{
    for (size_t i = 0; i < v->n_slots; i++) {
        fr_status st = fr_slot_set_default(fr_key_def_at(i), &v->slots[i]);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

fr_status fr_vehicle_slot_restore_default(fr_vehicle *v, size_t i)
{
    return fr_slot_set_default(fr_key_def_at(i), &v->slots[i]);
}

/* "section.key" or a bare key naming exactly one key; (size_t)-1 otherwise. */
static size_t resolve_key(const char *key)
{
    if (!key)
        return (size_t)-1;
    const char *dot = strchr(key, '.');
    if (dot) {
        char sec[32];
        size_t n = (size_t)(dot - key);
        if (n >= sizeof sec)
            return (size_t)-1;
        memcpy(sec, key, n);
        sec[n] = '\0';
        return fr_key_def_find(sec, dot + 1);
    }
    size_t found = (size_t)-1;
    for (size_t i = 0; i < fr_key_def_count(); i++) {
        const fr_vehicle_key_info *k = &fr_key_def_at(i)->info;
        if (strcmp(k->name, key) == 0 || (k->alias && strcmp(k->alias, key) == 0)) {
            if (found != (size_t)-1)
                return (size_t)-1;
            found = i;
        }
    }
    return found;
}

static bool present(const fr_slot *s)
{
    return s && (s->given || s->derived);
}

/* Effective SI value of section.name when present. */
static bool val(const fr_vehicle *v, const char *sec, const char *name, double *out)
{
    const fr_slot *s = fr_vehicle_slot(v, sec, name);
    if (!present(s))
        return false;
    *out = s->value;
    return true;
}

static double val_or_default(const fr_vehicle *v, const char *sec, const char *name)
{
    const fr_slot *s = fr_vehicle_slot(v, sec, name);
    return s ? s->value : NAN;
}

static bool given(const fr_vehicle *v, const char *sec, const char *name)
{
    const fr_slot *s = fr_vehicle_slot(v, sec, name);
    return s && s->given;
}

static void derive(fr_vehicle *v, const char *sec, const char *name, double value)
{
    fr_slot *s = fr_vehicle_slot(v, sec, name);
    s->derived = true;
    s->value = value;
}

/* ---- finalize: derived values and cross-key checks ---- */

typedef struct check_ctx {
    const fr_vehicle *v;
    const char *where; /* "--set" or NULL (then source:line) */
    fr_error *err;
} check_ctx;

static fr_status problem(const check_ctx *c, int line, const char *fmt, ...) FR_PRINTF(3, 4);
static fr_status problem(const check_ctx *c, int line, const char *fmt, ...)
{
    char msg[FR_ERROR_MESSAGE_MAX - 200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->where)
        return fr_error_set(c->err, FR_ERR_INPUT, "%s: %s", c->where, msg);
    return fr_error_set_at(c->err, FR_ERR_INPUT, c->v->source, line, "%s", msg);
}

static int line_of(const fr_vehicle *v, const char *sec, const char *name)
{
    const fr_slot *s = fr_vehicle_slot(v, sec, name);
    return s ? s->line : 0;
}

static int section_line(const fr_vehicle *v, const char *sec)
{
    for (int i = 0; fr_vehicle_sections[i]; i++)
        if (strcmp(fr_vehicle_sections[i], sec) == 0)
            return v->section_line[i];
    return 0;
}

static fr_status exclusive(const check_ctx *c, const char *sec, const char *a, const char *b)
{
    if (given(c->v, sec, a) && given(c->v, sec, b)) {
        int la = line_of(c->v, sec, a), lb = line_of(c->v, sec, b);
        return problem(c, la > lb ? la : lb, "[%s] gives both %s and %s; give one of them", sec,
                       a, b);
    }
    return FR_OK;
}

static void derive_end(fr_vehicle *v, const char *end)
{
    double ks = 0, kt = 0, rr = 0;
    bool has_ks = val(v, end, "spring_rate", &ks), has_kt = val(v, end, "tire_rate", &kt);
    if (!given(v, end, "ride_rate") && has_ks && has_kt)
        derive(v, end, "ride_rate", 2.0 * ks * kt / (ks + kt));
    if (!has_ks && given(v, end, "ride_rate") && has_kt && val(v, end, "ride_rate", &rr) &&
        kt > rr / 2.0)
        derive(v, end, "spring_rate", (rr / 2.0) * kt / (kt - rr / 2.0));
}

static void derive_all(fr_vehicle *v)
{
    double l = 0, lf = 0, lr = 0, ms = 0, cwf = 0, cwr = 0, di = 0;
    bool has_l = val(v, "body", "wheelbase", &l), has_lf = val(v, "body", "cg_to_front", &lf),
         has_lr = val(v, "body", "cg_to_rear", &lr);
    bool has_cw = val(v, "front", "corner_weight", &cwf) && val(v, "rear", "corner_weight", &cwr);
    if (!has_l && has_lf && has_lr) {
        l = lf + lr;
        has_l = true;
        derive(v, "body", "wheelbase", l);
    }
    if (!val(v, "body", "sprung_mass", &ms) && has_cw)
        derive(v, "body", "sprung_mass", 2.0 * (cwf + cwr));
    if (has_l && !has_lf) {
        if (has_lr)
            lf = l - lr, has_lf = true;
        else if (has_cw)
            lf = l * cwr / (cwf + cwr), has_lf = true;
        if (has_lf)
            derive(v, "body", "cg_to_front", lf);
    }
    if (has_l && !has_lr && has_lf) {
        lr = l - lf, has_lr = true;
        derive(v, "body", "cg_to_rear", lr);
    }
    if (val(v, "body", "sprung_mass", &ms) && has_lf && has_lr && lf + lr > 0) {
        if (!val(v, "front", "corner_weight", &cwf))
            derive(v, "front", "corner_weight", fr_corner_share_kg(ms, lf, lr, FR_AXLE_FRONT));
        if (!val(v, "rear", "corner_weight", &cwr))
            derive(v, "rear", "corner_weight", fr_corner_share_kg(ms, lf, lr, FR_AXLE_REAR));
    }
    double j;
    if (!val(v, "body", "pitch_inertia", &j) && val(v, "body", "dynamic_index", &di) &&
        val(v, "body", "sprung_mass", &ms) && has_lf && has_lr)
        derive(v, "body", "pitch_inertia", di * ms * lf * lr);
    derive_end(v, "front");
    derive_end(v, "rear");
}

static void fmt_len(const fr_vehicle *v, const char *sec, const char *name, char *buf, size_t n)
{
    char key[64];
    snprintf(key, sizeof key, "%s.%s", sec, name);
    fr_vehicle_format_key(v, key, buf, n);
}

static fr_status check_end(const check_ctx *c, const char *end)
{
    const fr_vehicle *v = c->v;
    double rr = 0, ks = 0, kt = 0;
    if (given(v, end, "ride_rate") && given(v, end, "tire_rate") && val(v, end, "ride_rate", &rr) &&
        val(v, end, "tire_rate", &kt)) {
        if (!(kt > rr / 2.0))
            return problem(c, line_of(v, end, "ride_rate"),
                           "[%s] ride_rate is for both wheels with the tire in series, so it "
                           "must be less than 2 x tire_rate",
                           end);
        if (given(v, end, "spring_rate") && val(v, end, "spring_rate", &ks)) {
            double expect = 2.0 * ks * kt / (ks + kt);
            if (fabs(rr - expect) > 0.03 * expect)
                return problem(c, line_of(v, end, "ride_rate"),
                               "[%s] ride_rate disagrees with spring_rate and tire_rate "
                               "(2 ks kt/(ks + kt) = %.6g N/m, given %.6g N/m); give two of the "
                               "three",
                               end, expect, rr);
        }
    }
    fr_status st = exclusive(c, end, "damping_ratio", "damper");
    return st;
}

fr_status fr_vehicle_finalize_at(fr_vehicle *v, const char *where, fr_error *err)
{
    for (size_t i = 0; i < v->n_slots; i++)
        if (!v->slots[i].given) {
            fr_status st = fr_vehicle_slot_restore_default(v, i);
            if (st != FR_OK)
                return fr_error_set(err, st, "out of memory");
        }
    if (fr_vehicle_unit_system(v) == FR_UNITS_SI && fr_vehicle_apply_si_defaults(v) != FR_OK)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    return fr_vehicle_check_derive(v, where, err);
}

fr_status fr_vehicle_check_derive(fr_vehicle *v, const char *where, fr_error *err)
{
    check_ctx c = {v, where, err};
    const fr_slot *name = fr_vehicle_slot(v, "vehicle", "name");
    if (!name->given)
        return problem(&c, section_line(v, "vehicle"),
                       "missing required key [vehicle] name (a short name such as 'mycar')");
    fr_status st = exclusive(&c, "body", "pitch_inertia", "dynamic_index");
    if (st == FR_OK)
        st = exclusive(&c, "quarter", "damping_ratio", "damping");
    if (st == FR_OK)
        st = check_end(&c, "front");
    if (st == FR_OK)
        st = check_end(&c, "rear");
    if (st != FR_OK)
        return st;

    double l = 0, lf = 0, lr = 0;
    if (given(v, "body", "wheelbase") && given(v, "body", "cg_to_front") &&
        given(v, "body", "cg_to_rear") && val(v, "body", "wheelbase", &l) &&
        val(v, "body", "cg_to_front", &lf) && val(v, "body", "cg_to_rear", &lr) &&
        fabs(lf + lr - l) > 0.005 * l) {
        char sl[64], sf[64], sr[64];
        fmt_len(v, "body", "wheelbase", sl, sizeof sl);
        fmt_len(v, "body", "cg_to_front", sf, sizeof sf);
        fmt_len(v, "body", "cg_to_rear", sr, sizeof sr);
        return problem(&c, line_of(v, "body", "wheelbase"),
                       "impossible geometry: cg_to_front + cg_to_rear = %s + %s differs from "
                       "wheelbase = %s by more than 0.5%%",
                       sf, sr, sl);
    }
    if (given(v, "body", "wheelbase") && val(v, "body", "wheelbase", &l)) {
        const char *which[2] = {"cg_to_front", "cg_to_rear"};
        for (int i = 0; i < 2; i++) {
            double x;
            if (given(v, "body", which[i]) && val(v, "body", which[i], &x) && !(x < l))
                return problem(&c, line_of(v, "body", which[i]),
                               "impossible geometry: %s must be shorter than the wheelbase "
                               "(the c.g. lies between the axles)",
                               which[i]);
        }
    }

    static const char *const ranges[][2] = {{"freq_min", "freq_max"}, {"speed_min", "speed_max"}};
    for (int i = 0; i < 2; i++) {
        double lo = val_or_default(v, "study", ranges[i][0]);
        double hi = val_or_default(v, "study", ranges[i][1]);
        if (!(lo < hi))
            return problem(&c, line_of(v, "study", ranges[i][1]),
                           "[study] %s must be greater than %s", ranges[i][1], ranges[i][0]);
    }

    derive_all(v);
    if (val(v, "body", "cg_to_front", &lf) && val(v, "body", "cg_to_rear", &lr) &&
        (!(lf > 0) || !(lr > 0)))
        return problem(&c, line_of(v, "body", "wheelbase"),
                       "impossible geometry: the c.g. must lie between the axles");
    return FR_OK;
}

fr_status fr_vehicle_finalize(fr_vehicle *v, fr_error *err)
{
    return fr_vehicle_finalize_at(v, NULL, err);
}

/* ---- identity ---- */

const char *fr_vehicle_name(const fr_vehicle *v)
{
    return fr_vehicle_slot(v, "vehicle", "name")->text;
}

const char *fr_vehicle_title(const fr_vehicle *v)
{
    const fr_slot *t = fr_vehicle_slot(v, "vehicle", "title");
    return (t->given && t->text[0]) ? t->text : fr_vehicle_name(v);
}

const char *fr_vehicle_notes(const fr_vehicle *v)
{
    return fr_vehicle_slot(v, "vehicle", "notes")->text;
}

const char *fr_vehicle_source(const fr_vehicle *v)
{
    return v->source;
}

fr_unit_system fr_vehicle_unit_system(const fr_vehicle *v)
{
    const fr_slot *u = fr_vehicle_slot(v, "vehicle", "units");
    if (u->given)
        return strcmp(u->text, "imperial") == 0 ? FR_UNITS_IMPERIAL : FR_UNITS_SI;
    int imperial = 0, si = 0;
    for (size_t i = 0; i < v->n_slots; i++) {
        const fr_slot *s = &v->slots[i];
        if (!s->given || !s->unit || s->unit->kind == FR_KIND_RATIO ||
            s->unit->kind == FR_KIND_FREQUENCY || s->unit->kind == FR_KIND_TIME)
            continue;
        if (fr_unit_is_imperial(s->unit))
            imperial++;
        else
            si++;
    }
    return imperial > si ? FR_UNITS_IMPERIAL : FR_UNITS_SI;
}

/* ---- generic access ---- */

bool fr_vehicle_has(const fr_vehicle *v, const char *key)
{
    size_t i = resolve_key(key);
    return i != (size_t)-1 && present(&v->slots[i]);
}

bool fr_vehicle_derived(const fr_vehicle *v, const char *key)
{
    size_t i = resolve_key(key);
    return i != (size_t)-1 && !v->slots[i].given && v->slots[i].derived;
}

bool fr_vehicle_value(const fr_vehicle *v, const char *key, double *si_value)
{
    size_t i = resolve_key(key);
    if (i == (size_t)-1) {
        if (si_value)
            *si_value = NAN;
        return false;
    }
    if (si_value)
        *si_value = v->slots[i].value;
    return present(&v->slots[i]);
}

fr_status fr_vehicle_require(const fr_vehicle *v, const char *key, const char *purpose,
                             double *si_value, fr_error *err)
{
    double x = NAN;
    bool has = fr_vehicle_value(v, key, &x);
    if (!has && isnan(x))
        return fr_error_set(err, FR_ERR_INPUT, "vehicle '%s' has no %s (needed for %s)",
                            fr_vehicle_name(v), key, purpose ? purpose : "this item");
    if (si_value)
        *si_value = x;
    return FR_OK;
}

size_t fr_vehicle_list(const fr_vehicle *v, const char *key, const double **values)
{
    size_t i = resolve_key(key);
    if (i == (size_t)-1 || fr_key_def_at(i)->info.type != FR_KEY_LIST) {
        if (values)
            *values = NULL;
        return 0;
    }
    if (values)
        *values = v->slots[i].list;
    return v->slots[i].n_list;
}

const char *fr_vehicle_text(const fr_vehicle *v, const char *key)
{
    size_t i = resolve_key(key);
    if (i == (size_t)-1 || !v->slots[i].text)
        return "";
    return v->slots[i].text;
}

/* ---- model records ---- */

static fr_status need(const fr_vehicle *v, const char *sec, const char *name, const char *model,
                      double *out, fr_error *err)
{
    if (val(v, sec, name, out))
        return FR_OK;
    return fr_error_set(err, FR_ERR_INPUT, "vehicle '%s' has no %s.%s (needed for the %s)",
                        fr_vehicle_name(v), sec, name, model);
}

/* One input a model record needs: where it is in the file and where it goes. */
typedef struct needed {
    const char *section, *name;
    double *out;
} needed;

/* Every input of the list, in order; the first missing one is the error. */
static fr_status need_all(const fr_vehicle *v, const char *model, const needed *list, size_t n,
                          fr_error *err)
{
    for (size_t i = 0; i < n; i++) {
        fr_status st = need(v, list[i].section, list[i].name, model, list[i].out, err);
        if (st != FR_OK)
            return st;
    }
    return FR_OK;
}

fr_status fr_vehicle_quarter_car(const fr_vehicle *v, fr_quarter_car *out, fr_error *err)
{
    const char *model = "quarter car";
    fr_quarter_car q = {0};
    double zeta = val_or_default(v, "quarter", "damping_ratio");
    bool in_use = given(v, "quarter", "sprung_mass") || given(v, "quarter", "unsprung_mass") ||
                  given(v, "quarter", "spring_rate") || given(v, "quarter", "tire_rate");
    if (in_use) {
        const needed list[] = {{"quarter", "sprung_mass", &q.sprung_mass_kg},
                               {"quarter", "unsprung_mass", &q.unsprung_mass_kg},
                               {"quarter", "spring_rate", &q.spring_rate_n_per_m},
                               {"quarter", "tire_rate", &q.tire_rate_n_per_m}};
        fr_status st = need_all(v, model, list, sizeof list / sizeof list[0], err);
        if (st != FR_OK)
            return st;
        if (!val(v, "quarter", "damping", &q.damping_n_s_per_m))
            q.damping_n_s_per_m =
                fr_damping_coefficient(zeta, q.spring_rate_n_per_m, q.sprung_mass_kg);
        q.tire_damping_n_s_per_m = val_or_default(v, "quarter", "tire_damping");
    } else {
        const char *end = fr_vehicle_slot(v, "quarter", "corner")->text;
        if (strcmp(end, "rear") != 0)
            end = "front";
        const needed list[] = {{end, "corner_weight", &q.sprung_mass_kg},
                               {end, "unsprung_mass", &q.unsprung_mass_kg},
                               {end, "spring_rate", &q.spring_rate_n_per_m},
                               {end, "tire_rate", &q.tire_rate_n_per_m}};
        fr_status st = need_all(v, model, list, sizeof list / sizeof list[0], err);
        if (st != FR_OK)
            return st;
        if (!val(v, end, "damper", &q.damping_n_s_per_m)) {
            if (!given(v, "quarter", "damping_ratio"))
                zeta = val_or_default(v, end, "damping_ratio");
            q.damping_n_s_per_m =
                fr_damping_coefficient(zeta, q.spring_rate_n_per_m, q.sprung_mass_kg);
        }
        q.tire_damping_n_s_per_m = given(v, "quarter", "tire_damping")
                                       ? val_or_default(v, "quarter", "tire_damping")
                                       : val_or_default(v, end, "tire_damping");
    }
    *out = q;
    return FR_OK;
}

/* Damping ratio of one end of the pitch plane: given, from the per-wheel damper (both wheels
 * of the axle on the axle's ride rate and share of Ms), or the key's default. */
static double end_zeta(const fr_vehicle *v, const char *end, double axle_rate, double axle_mass)
{
    double c;
    if (!given(v, end, "damping_ratio") && val(v, end, "damper", &c) && axle_rate > 0 &&
        axle_mass > 0)
        return fr_damping_ratio(FR_WHEELS_PER_AXLE * c, axle_rate, axle_mass);
    return val_or_default(v, end, "damping_ratio");
}

fr_status fr_vehicle_pitch_plane(const fr_vehicle *v, fr_pitch_plane *out, fr_error *err)
{
    const char *model = "pitch plane";
    fr_pitch_plane p = {0};
    const needed list[] = {{"body", "sprung_mass", &p.sprung_mass_kg},
                           {"body", "pitch_inertia", &p.pitch_inertia_kg_m2},
                           {"body", "cg_to_front", &p.cg_to_front_m},
                           {"body", "cg_to_rear", &p.cg_to_rear_m},
                           {"front", "ride_rate", &p.front_rate_n_per_m},
                           {"rear", "ride_rate", &p.rear_rate_n_per_m}};
    fr_status st = need_all(v, model, list, sizeof list / sizeof list[0], err);
    if (st != FR_OK)
        return st;
    double ms = p.sprung_mass_kg, lf = p.cg_to_front_m, lr = p.cg_to_rear_m;
    p.front_damping_ratio = end_zeta(v, "front", p.front_rate_n_per_m,
                                     fr_axle_share_kg(ms, lf, lr, FR_AXLE_FRONT));
    p.rear_damping_ratio = end_zeta(v, "rear", p.rear_rate_n_per_m,
                                    fr_axle_share_kg(ms, lf, lr, FR_AXLE_REAR));
    *out = p;
    return FR_OK;
}

/* Per-wheel damper of one end: given, or from its damping ratio on the wheel's spring rate and
 * the wheel's share of the sprung mass (Ms lr / l / 2 at the front). The share comes from Ms and
 * the c.g., not from a given corner_weight: that key may hold the tire load (see its meaning),
 * and the body the model moves is Ms on lf, lr. */
static double end_damper(const fr_vehicle *v, const char *end, const fr_full_car *f)
{
    double c;
    if (val(v, end, "damper", &c))
        return c;
    fr_axle axle = strcmp(end, "front") == 0 ? FR_AXLE_FRONT : FR_AXLE_REAR;
    double k = axle == FR_AXLE_FRONT ? f->spring_front_n_per_m : f->spring_rear_n_per_m;
    return fr_damping_coefficient(val_or_default(v, end, "damping_ratio"), k,
                               fr_corner_share_kg(f->sprung_mass_kg, f->cg_to_front_m,
                                                  f->cg_to_rear_m, axle));
}

/* The full car's record from the file; `with_roll` false leaves roll inertia and track out of
 * the needed inputs (the half car) and sets them to 1 (the bounce-pitch model never reads them,
 * fr_full_car_check wants them > 0). */
static fr_status body_car(const fr_vehicle *v, const char *model, bool with_roll, fr_full_car *out,
                          fr_error *err)
{
    fr_full_car f = {0};
    double tf = 2.0, tr = 2.0;
    f.roll_inertia_kg_m2 = 1.0;
    const needed list[] = {{"body", "sprung_mass", &f.sprung_mass_kg},
                           {"body", "pitch_inertia", &f.pitch_inertia_kg_m2},
                           {"body", "roll_inertia", &f.roll_inertia_kg_m2},
                           {"body", "cg_to_front", &f.cg_to_front_m},
                           {"body", "cg_to_rear", &f.cg_to_rear_m},
                           {"body", "track_front", &tf},
                           {"body", "track_rear", &tr},
                           {"front", "spring_rate", &f.spring_front_n_per_m},
                           {"rear", "spring_rate", &f.spring_rear_n_per_m},
                           {"front", "tire_rate", &f.tire_rate_front_n_per_m},
                           {"rear", "tire_rate", &f.tire_rate_rear_n_per_m},
                           {"front", "unsprung_mass", &f.unsprung_front_kg},
                           {"rear", "unsprung_mass", &f.unsprung_rear_kg}};
    for (size_t i = 0; i < sizeof list / sizeof list[0]; i++) {
        bool roll_key = strcmp(list[i].name, "roll_inertia") == 0 ||
                        strncmp(list[i].name, "track_", 6) == 0;
        if (roll_key && !with_roll)
            continue;
        fr_status st = need(v, list[i].section, list[i].name, model, list[i].out, err);
        if (st != FR_OK)
            return st;
    }
    f.half_track_front_m = tf / 2.0;
    f.half_track_rear_m = tr / 2.0;
    f.damper_front_n_s_per_m = end_damper(v, "front", &f);
    f.damper_rear_n_s_per_m = end_damper(v, "rear", &f);
    f.tire_damping_front_n_s_per_m = val_or_default(v, "front", "tire_damping");
    f.tire_damping_rear_n_s_per_m = val_or_default(v, "rear", "tire_damping");
    *out = f;
    return FR_OK;
}

fr_status fr_vehicle_full_car(const fr_vehicle *v, fr_full_car *out, fr_error *err)
{
    return body_car(v, "full car", true, out, err);
}

fr_status fr_vehicle_half_car(const fr_vehicle *v, fr_full_car *out, fr_error *err)
{
    if (fr_vehicle_full_car(v, out, NULL) == FR_OK)
        return FR_OK;
    return body_car(v, "half car", false, out, err);
}

/* ---- study and geometry ---- */

void fr_vehicle_study(const fr_vehicle *v, fr_study *out)
{
    fr_study s;
    s.speed_m_per_s = val_or_default(v, "study", "speed");
    s.bump_height_m = val_or_default(v, "study", "bump_height");
    s.bump_length_m = val_or_default(v, "study", "bump_length");
    s.road_class = fr_vehicle_slot(v, "study", "road_class")->text[0];
    s.road_smooth = strcmp(fr_vehicle_slot(v, "study", "road")->text, "smooth") == 0;
    s.road_nu0_cycle_per_m = val_or_default(v, "study", "road_nu0");
    s.seed = (uint64_t)val_or_default(v, "study", "seed");
    s.road_length_m = val_or_default(v, "study", "road_length");
    s.duration_s = val_or_default(v, "study", "duration");
    s.time_step_s = val_or_default(v, "study", "time_step");
    s.peak_time_step_s = val_or_default(v, "study", "peak_time_step");
    s.random_time_step_s = val_or_default(v, "study", "random_time_step");
    s.random_duration_min_s = val_or_default(v, "study", "random_duration_min");
    s.random_rms_start_s = val_or_default(v, "study", "random_rms_start");
    s.flat_ride_time_step_s = val_or_default(v, "study", "flat_ride_time_step");
    s.imbalance_mass_kg = val_or_default(v, "study", "imbalance_mass");
    s.imbalance_radius_m = val_or_default(v, "study", "imbalance_radius");
    s.freq_min_hz = val_or_default(v, "study", "freq_min");
    s.freq_max_hz = val_or_default(v, "study", "freq_max");
    s.speed_min_m_per_s = val_or_default(v, "study", "speed_min");
    s.speed_max_m_per_s = val_or_default(v, "study", "speed_max");
    s.model_coupled = strcmp(fr_vehicle_slot(v, "study", "model")->text, "coupled") == 0;
    *out = s;
}

static double geo_or(const fr_vehicle *v, const char *sec, const char *name, double fallback)
{
    double x;
    return val(v, sec, name, &x) ? x : fallback;
}

/* A key whose default is a share of another key (the key table's default_factor x
 * default_of): its value, else that share, NaN when the other key has no value either. */
static double scaled_or_default(const fr_vehicle *v, const char *sec, const char *name)
{
    const fr_key_def *k = fr_key_def_named(sec, name);
    double of = NAN;
    if (k && k->default_of && !fr_vehicle_value(v, k->default_of, &of))
        of = NAN;
    return geo_or(v, sec, name, k ? k->default_factor * of : NAN);
}

void fr_vehicle_geometry(const fr_vehicle *v, fr_geometry *out)
{
    fr_geometry g;
    g.wheelbase_m = geo_or(v, "body", "wheelbase", NAN);
    g.cg_to_front_m = geo_or(v, "body", "cg_to_front", NAN);
    g.cg_height_m = val_or_default(v, "body", "cg_height");
    g.wheel_radius_m = val_or_default(v, "geometry", "wheel_radius");
    g.rolling_radius_m = geo_or(v, "geometry", "rolling_radius", g.wheel_radius_m);
    g.front_overhang_m = scaled_or_default(v, "geometry", "front_overhang");
    g.rear_overhang_m = scaled_or_default(v, "geometry", "rear_overhang");
    g.body_height_m = val_or_default(v, "geometry", "body_height");
    g.ground_clearance_m = val_or_default(v, "geometry", "ground_clearance");
    g.bonnet_height_m = val_or_default(v, "geometry", "bonnet_height");
    g.seat_front_m = geo_or(v, "geometry", "seat_front", NAN);
    g.seat_rear_m = geo_or(v, "geometry", "seat_rear", NAN);
    g.style = fr_vehicle_slot(v, "geometry", "style")->text;
    *out = g;
}

/* ---- formatting ---- */

void fr_vehicle_format_si(const fr_vehicle *v, fr_unit_kind kind, double si_value, int sig,
                          char *buf, size_t buf_size)
{
    const fr_unit *u = fr_unit_display(kind, fr_vehicle_unit_system(v));
    double x = si_value;
    if (u)
        fr_unit_from_si_as(u, kind, si_value, &x);
    char num[64];
    fr_fmt_sig(x, sig > 0 ? sig : 4, num, sizeof num);
    if (u && u->name[0])
        snprintf(buf, buf_size, "%s %s", num, u->name);
    else
        snprintf(buf, buf_size, "%s", num);
}

/* The key's definition and slot for a format function, buf emptied; false (nothing to
 * write) for no buffer or an unknown key. */
static bool format_target(const fr_vehicle *v, const char *key, char *buf, size_t buf_size,
                          const fr_key_def **k, const fr_slot **s)
{
    if (!buf || buf_size == 0)
        return false;
    buf[0] = '\0';
    size_t i = resolve_key(key);
    if (i == (size_t)-1)
        return false;
    *k = fr_key_def_at(i);
    *s = &v->slots[i];
    return true;
}

void fr_vehicle_format_key(const fr_vehicle *v, const char *key, char *buf, size_t buf_size)
{
    const fr_key_def *k;
    const fr_slot *s;
    if (!format_target(v, key, buf, buf_size, &k, &s))
        return;
    switch (k->info.type) {
    case FR_KEY_TEXT:
    case FR_KEY_CHOICE:
        snprintf(buf, buf_size, "%s", s->text ? s->text : "");
        return;
    case FR_KEY_INTEGER:
        fr_fmt_sig(s->value, 17, buf, buf_size);
        return;
    case FR_KEY_LIST: {
        size_t used = 0;
        const fr_unit *u = s->unit ? s->unit : fr_unit_display(k->info.kind, fr_vehicle_unit_system(v));
        for (size_t j = 0; j < s->n_list && used + 1 < buf_size; j++) {
            double x = s->list[j];
            if (u)
                fr_unit_from_si_as(u, k->info.kind, s->list[j], &x);
            char num[64];
            fr_fmt_sig(x, 10, num, sizeof num);
            used += (size_t)snprintf(buf + used, buf_size - used, "%s%s", j ? ", " : "", num);
        }
        if (u && u->name[0] && used + 1 < buf_size)
            snprintf(buf + used, buf_size - used, " %s", u->name);
        return;
    }
    case FR_KEY_NUMBER:
        if (!present(s) && isnan(s->value))
            return;
        if (s->given && s->raw) {
            /* exactly as written (spelling of the unit included) */
            snprintf(buf, buf_size, "%s", s->raw);
            return;
        }
        fr_vehicle_format_si(v, k->info.kind, s->value, 5, buf, buf_size);
        return;
    }
}

void fr_vehicle_format_as_key(const fr_vehicle *v, const char *key, double si_value, int sig,
                              char *buf, size_t buf_size)
{
    const fr_key_def *k;
    const fr_slot *s;
    if (!format_target(v, key, buf, buf_size, &k, &s))
        return;
    if (k->info.type != FR_KEY_NUMBER && k->info.type != FR_KEY_LIST)
        return;
    if (!s->given || !s->unit) {
        fr_vehicle_format_si(v, k->info.kind, si_value, sig, buf, buf_size);
        return;
    }
    double x = si_value;
    fr_unit_from_si_as(s->unit, k->info.kind, si_value, &x);
    char num[64];
    fr_fmt_sig(x, sig > 0 ? sig : 4, num, sizeof num);
    if (s->unit->name[0])
        snprintf(buf, buf_size, "%s %s", num, s->unit->name);
    else
        snprintf(buf, buf_size, "%s", num);
}

fr_status fr_vehicle_write_ini(const fr_vehicle *v, fr_strbuf *out, fr_error *err)
{
    fr_strbuf_appendf(out, "; %s\n", fr_vehicle_title(v));
    for (int si = 0; fr_vehicle_sections[si]; si++) {
        const char *sec = fr_vehicle_sections[si];
        bool header = false;
        for (size_t i = 0; i < v->n_slots; i++) {
            const fr_key_def *k = fr_key_def_at(i);
            const fr_slot *s = &v->slots[i];
            if (strcmp(k->info.section, sec) != 0 || !s->given)
                continue;
            if (!header) {
                fr_strbuf_appendf(out, "\n[%s]\n", sec);
                header = true;
            }
            const char *name = (s->via_alias && k->info.alias) ? k->info.alias : k->info.name;
            fr_strbuf_appendf(out, "%s = %s\n", name, s->raw ? s->raw : "");
        }
    }
    if (out->failed)
        return fr_error_set(err, FR_ERR_NOMEM, "out of memory");
    return FR_OK;
}

static bool outside_soft(const fr_vehicle_key_info *k, double si)
{
    return (isfinite(k->range.soft_min) && si < k->range.soft_min) ||
           (isfinite(k->range.soft_max) && si > k->range.soft_max);
}

size_t fr_vehicle_warnings(const fr_vehicle *v, fr_strbuf *out)
{
    size_t n = 0;
    for (size_t i = 0; v && i < v->n_slots; i++) {
        const fr_slot *sl = &v->slots[i];
        const fr_vehicle_key_info *k = &fr_key_def_at(i)->info;
        if (!sl->given || (k->type != FR_KEY_NUMBER && k->type != FR_KEY_LIST))
            continue;
        bool out_of = k->type == FR_KEY_NUMBER && outside_soft(k, sl->value);
        for (size_t j = 0; !out_of && k->type == FR_KEY_LIST && j < sl->n_list; j++)
            out_of = outside_soft(k, sl->list[j]);
        if (!out_of)
            continue;
        const char *su = fr_unit_kind_si(k->kind);
        if (sl->line > 0)
            fr_strbuf_appendf(out, "%s:%d: ", v->source, sl->line);
        else
            fr_strbuf_append(out, "--set: ");
        fr_strbuf_appendf(out,
                          "warning: %s.%s = %s is outside the plausible range %g to %g%s%s "
                          "(results are computed, but this is unlike a road car)\n",
                          k->section, k->name, sl->raw ? sl->raw : "?", k->range.soft_min,
                          k->range.soft_max, su[0] ? " " : "", su);
        n++;
    }
    return n;
}
