/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rows of the comparison report (compare_rows.c): what compare_report.c puts in its
 * tables, named and formatted as the one-vehicle report names and formats them. */
#ifndef FLATRIDE_COMPARE_PRIVATE_H
#define FLATRIDE_COMPARE_PRIVATE_H

#include <stdbool.h>

#include "flatride/dataset.h"
#include "flatride/mustache.h"

typedef struct fr_vehicle fr_vehicle;

/* The scalars of one item, base (a) against candidate (b), in v's display units: a row per
 * scalar the report's value list would name (its label, or the quantity's name), with both
 * values, the change, and the change in % when both are positive magnitudes. review: the
 * course's apparatus is left out and no name cites a slide. shown (an object, the document's
 * so far): a row whose quantity and values an earlier table showed is left out, and each row
 * given is added. */
fr_mval *rp_compare_scalar_rows(const fr_vehicle *v, const fr_dataset *a, const fr_dataset *b,
                                bool review, fr_mval *shown);

/* Append to list a row per verdict of the item (a pass/fail of a guideline or criterion, a
 * comfort band, the kind of a mode), named in words from the item's own data; notes that
 * are not verdicts (method, inputs, what a marker means) are not rows. heading: the item's
 * caption, shown beside each row; v: the units of the names' numbers. */
void rp_compare_verdict_rows(fr_mval *list, const fr_vehicle *v, const char *heading,
                             const fr_dataset *a, const fr_dataset *b);

/* ---- the inputs (compare_inputs.c) ---- */
/* A row per key whose value differs between a and b (section, name in words, both values
 * in the document's display units; a default said as one); at_base_conditions: a [study]
 * key's row says the candidate's is not used. */
fr_mval *rp_compare_changes(const fr_vehicle *a, const fr_vehicle *b, bool at_base_conditions);
/* A copy of cand with every [study] key that differs from base's set to base's value (its
 * default where base gives none): like with like. NULL (err set) on failure. */
fr_vehicle *rp_compare_at_base_conditions(const fr_vehicle *base, const fr_vehicle *cand,
                                          fr_error *err);
/* The study conditions results depend on, in words: "50 km/h; ISO 8608 class C road,
 * Gillespie rough road; a 50 mm bump". */
void rp_compare_conditions_text(const fr_vehicle *v, char *buf, size_t n);
/* text with every key of the key table it names ("quarter.laden_sprung_mass",
 * "pitch_inertia") in words ("laden sprung mass", "pitch inertia"). */
void rp_words_of_keys(const char *text, char *out, size_t n);

#endif
