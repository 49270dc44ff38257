/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * flatride/title.h - titles and texts as fields: what a figure, table or sentence says, the
 * course reference it cites and the vehicle it is about, kept apart by whoever writes them.
 *
 * A reader asks fr_title_compose for the form it shows: the course profile with its
 * references, the review profile without, one vehicle's chart or a comparison's "A vs B".
 * Nothing downstream edits a composed string to recover another form.
 *
 *     fr_title t = {.text = "Road gain for several unsprung masses", .ref = "slide 53"};
 *     fr_title_compose(&t, &(fr_title_options){.course_ref = true}, buf, sizeof buf);
 *         -> "Road gain for several unsprung masses (slide 53)"
 *     fr_title v = {.text = "side elevation", .vehicle = "Jaguar",
 *                   .vehicle_form = FR_VEHICLE_LEAD};
 *     fr_title_compose(&v, &(fr_title_options){.vehicle = true}, buf, sizeof buf);
 *         -> "Jaguar: side elevation"
 *     fr_title_compose(&v, &(fr_title_options){.vehicle = true, .vehicles = names,
 *                      .n_vehicles = 2}, buf, sizeof buf);
 *         -> "side elevation: base vs candidate"
 *
 * The strings are borrowed: a title points at its caller's text (static or on the stack);
 * fr_title_dup makes an owned copy for whoever keeps it longer (a chart).
 */
#ifndef FLATRIDE_TITLE_H
#define FLATRIDE_TITLE_H

#include <stdbool.h>
#include <stddef.h>

/* Where the course reference stands. */
typedef enum fr_ref_form {
    FR_REF_PAREN, /* "text (slide 28)after" */
    FR_REF_COMMA, /* "text, slide 10after": inside a parenthesis text opened and after closes */
    FR_REF_LEAD   /* "slide 28: text" */
} fr_ref_form;

/* Where the vehicle's name stands. */
typedef enum fr_vehicle_form {
    FR_VEHICLE_LEAD, /* "Jaguar: text" */
    FR_VEHICLE_TRAIL /* "text: Jaguar detail" */
} fr_vehicle_form;

typedef struct fr_title {
    const char *text;  /* what it says, without reference or vehicle; NULL = "" */
    const char *ref;   /* the course apparatus: "slide 28", "slides 23-25", "seed 003", or a
                        * remark only the course profile makes ("with the course's values");
                        * NULL = none */
    fr_ref_form ref_form;
    const char *after; /* words after the reference (": simple fs ...", ")"); NULL = none */
    const char *vehicle; /* the vehicle's title; NULL = about no vehicle in particular */
    fr_vehicle_form vehicle_form;
    const char *detail;  /* said of that one vehicle after its name (" (zeta = 0.3)"); left
                          * out when a comparison names several */
    /* The text goes on with this one (a sentence citing a second source), composed with the
     * same options before the vehicle's name; NULL = it ends here. */
    const struct fr_title *then;
} fr_title;

typedef struct fr_title_options {
    bool course_ref; /* with the course reference (the course profile); false: the review's */
    bool vehicle;    /* with the vehicle's name (and detail) */
    /* A comparison: these names, listed at the end as ": A vs B" in place of the title's own
     * vehicle and detail (a title of no vehicle gets them too). NULL/0 = the title's own. */
    const char *const *vehicles;
    size_t n_vehicles;
} fr_title_options;

/* Write the composed text into out (always NUL-terminated when out_size > 0, cut at
 * out_size - 1 bytes). Returns the length the whole text has (as snprintf), so a return
 * >= out_size says it was cut. NULL options = course reference and vehicle, as written. */
size_t fr_title_compose(const fr_title *t, const fr_title_options *o, char *out,
                        size_t out_size);

/* An owned copy (one allocation; its strings and the titles it goes on with inside it), or
 * NULL when out of memory.
 * fr_title_free(NULL) is a no-op. */
fr_title *fr_title_dup(const fr_title *t);
void fr_title_free(fr_title *t);

#endif
