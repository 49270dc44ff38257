/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * gsl_quiet.h - GSL's error handler, set once for the whole process (private to src/model).
 *
 * GSL reports every error through one process-wide handler (gsl_set_error_handler); its
 * default prints "gsl: file:line: ERROR: ..." and calls abort(). That handler is the one piece
 * of global state flatride keeps, because GSL forces it: fr_gsl_quiet() installs GSL's "off"
 * handler (GSL then only returns its error code) exactly once, thread-safely, and nothing ever
 * restores the aborting default. Every GSL call in src/model checks its return code and turns
 * it into an fr_error that names the quantity and the input key behind it (fr_gsl_explain).
 * Call fr_gsl_quiet() before the first GSL call of each entry point. (Saving and restoring the
 * handler around each call, as before, raced between worker threads: one thread could restore
 * the aborting default while another was inside GSL.)
 */
#ifndef FLATRIDE_MODEL_GSL_QUIET_H
#define FLATRIDE_MODEL_GSL_QUIET_H

void fr_gsl_quiet(void);

/* GSL's code in words a user can act on ("the integrand is singular: ..."), for messages of the
 * form "<quantity>: <this> (<key advice>)". Never NULL. */
const char *fr_gsl_explain(int gsl_code);

#endif
