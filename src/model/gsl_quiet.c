/* SPDX-License-Identifier: GPL-3.0-or-later */
/* GSL's process-wide error handler, installed once (see gsl_quiet.h for why). */
#include "gsl_quiet.h"

#include <pthread.h>

#include <gsl/gsl_errno.h>

static pthread_once_t g_once = PTHREAD_ONCE_INIT; /* pthread_once's own state, never written */

static void install(void)
{
    (void)gsl_set_error_handler_off();
}

void fr_gsl_quiet(void)
{
    pthread_once(&g_once, install);
}

const char *fr_gsl_explain(int gsl_code)
{
    switch (gsl_code) {
    case GSL_ESING:
        return "the quantity is unbounded (a singularity: an undamped resonance or a zero "
               "divisor)";
    case GSL_EMAXITER:
        return "the calculation does not converge within its iteration limit";
    case GSL_EROUND:
        return "rounding errors prevent the requested accuracy";
    case GSL_EDIVERGE:
        return "the integral diverges";
    case GSL_EDOM:
    case GSL_EINVAL:
    case GSL_EBADFUNC:
        return "an input is outside the range the method can handle (infinite or not a number)";
    case GSL_ENOMEM:
        return "out of memory";
    case GSL_EOVRFLW:
    case GSL_EUNDRFLW:
        return "an intermediate value overflows the number range";
    default:
        return gsl_strerror(gsl_code);
    }
}
