/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * libFuzzer target: sweep axis specs (fr_sweep_add_axis) on a built-in vehicle. The first
 * byte picks the vehicle; the rest is one spec, or two (a grid) on two lines. A refused spec
 * gives one line that starts with "sweep". An accepted one has finite SI values, and the text
 * of a point (fr_sweep_point_text, what a gap's note and the chart call the point) is the
 * --set it stands for: each "KEY=VALUE unit" of it is taken by fr_vehicle_set or refused
 * with a "--set: " message, and when taken gives the point's value to the 6 significant
 * digits the text carries.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/sweep.h"
#include "flatride/vehicle.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void one_line_or_abort(const fr_error *err, const char *prefix)
{
    if (!err->message[0] || strchr(err->message, '\n') ||
        strncmp(err->message, prefix, strlen(prefix)) != 0) {
        fprintf(stderr, "bad message (want '%s...'): '%s'\n", prefix, err->message);
        abort();
    }
}

/* Point p's text applied to a copy of base, one "KEY=VALUE unit" at a time. */
static void check_point_text(const fr_sweep *s, const fr_vehicle *base, size_t p)
{
    char text[1024];
    fr_sweep_point_text(s, p, text, sizeof text);
    if (!text[0] || strchr(text, '\n'))
        abort();
    fr_vehicle *v = fr_vehicle_clone(base);
    if (!v)
        return;
    size_t rest = p;
    char *save = NULL;
    char *part = strtok_r(text, ",", &save);
    for (size_t a = 0; a < fr_sweep_axis_count(s); a++) {
        fr_sweep_axis_view ax = fr_sweep_axis_at(s, a);
        size_t i = rest % ax.n;
        rest /= ax.n;
        if (!part)
            abort(); /* one assignment per axis */
        fr_error err;
        fr_error_clear(&err);
        if (fr_vehicle_set(v, part, &err) == FR_OK) {
            double got = NAN;
            if (fr_vehicle_value(v, ax.key, &got) && isfinite(ax.si_values[i]) &&
                !(fabs(got - ax.si_values[i]) <= 1e-5 * fabs(ax.si_values[i]) + 1e-300)) {
                fprintf(stderr, "point %zu: '%s' gives %.17g, the point is %.17g\n", p, part,
                        got, ax.si_values[i]);
                abort();
            }
        } else {
            one_line_or_abort(&err, "--set: ");
        }
        part = strtok_r(NULL, ",", &save);
    }
    fr_vehicle_destroy(v);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 || size > 512)
        return 0;
    /* Each built-in is read once per process (the sweep works on its own copy): parsing it
     * anew for every input was most of the time of an execution. */
    static fr_vehicle *loaded[16];
    size_t which = data[0] % fr_builtin_count();
    if (which >= sizeof loaded / sizeof loaded[0])
        return 0;
    if (!loaded[which] && !(loaded[which] = fr_vehicle_load_builtin(fr_builtin_at(which)->name, NULL)))
        abort(); /* built-ins always load */
    const fr_vehicle *base = loaded[which];
    char text[513];
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    fr_sweep *s = fr_sweep_create(base, NULL);
    if (!s)
        return 0;
    bool ok = true;
    char *save = NULL;
    for (char *spec = strtok_r(text, "\n", &save); spec; spec = strtok_r(NULL, "\n", &save)) {
        fr_error err;
        fr_error_clear(&err);
        if (fr_sweep_add_axis(s, spec, &err) != FR_OK) {
            if (err.status != FR_ERR_NOMEM && err.status != FR_ERR_LIMIT)
                one_line_or_abort(&err, "sweep");
            ok = false;
            break;
        }
    }
    size_t n = fr_sweep_point_count(s);
    if (ok && n > 0) {
        size_t product = 1;
        for (size_t a = 0; a < fr_sweep_axis_count(s); a++) {
            fr_sweep_axis_view ax = fr_sweep_axis_at(s, a);
            if (ax.n == 0)
                abort();
            for (size_t i = 0; i < ax.n; i++)
                if (!isfinite(ax.si_values[i]))
                    abort();
            product *= ax.n;
        }
        if (product != n)
            abort();
        check_point_text(s, base, 0);
        check_point_text(s, base, n / 2);
        check_point_text(s, base, n - 1);
    }
    fr_sweep_destroy(s);
    return 0;
}
