/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Errata of the course material, as data in the program (the seeds and their notes are not
 * available where flatride runs). Each belongs to the report section whose numbers it
 * corrects; the report lists those of the sections it contains.
 */
#include "flatride/report.h"

static const fr_erratum errata[] = {
    {"quarter", "Wiegand slides, slide 20", "critical damping cc = 4k/m",
     "cc = sqrt(4 k m) = 2 sqrt(k m)",
     "the damping ratio is c / (2 sqrt(k m)); 4k/m is not even a damping coefficient", true,
     "critical damping is cc = 2 sqrt(k m), not the 4k/m of the course slides"},
    {"holding", "Wiegand slides, slide 28", "Wus column as printed; fn = 86.04 cpm",
     "Wus = 145 lb x (1 + change); fn = 86.01 cpm with standard g",
     "the column is rounded for display, and 86.04 cpm is what g = 386.4 in/s^2 gives", false, NULL},
    {"trans", "Wiegand slides, slide 49", "K1 = ks/ms, K2 = kt/ms",
     "K1 = kt/ms, K2 = ks/ms in Gillespie's closed form",
     "with the slide's labels the road gain peaks near 976, the typographical error slide 70 "
     "complains about", false, NULL},
    {"trans", "Dayal / Gillespie notes", "axle-input gain numerator K1 w^2",
     "K2 w^2 (the tire rate term)", "the axle force acts through the tire rate", false, NULL},
    {"trans", "Dayal / Gillespie notes", "body-input gain denominator term (K1 + K2 mu + K2) w",
     "(K1 + K2 mu + K2) w^2", "the term is an acceleration term, so w is squared", false, NULL},
    {"imbalance", "Wiegand slides, slide 68", "sprung acceleration = (F/mus) x axle gain",
     "sprung acceleration = (F/ms) x axle gain",
     "the axle gain is defined as ms zs''/Fus; F/mus overstates it by ms/mus (5.7 for the "
     "course car)", true,
     "the body's response to an axle force is (F/ms) times the axle gain, as defined by "
     "ms zs''/Fus; the course's F/mus would overstate it by ms/mus"},
    {"road", "Dayal / Gillespie notes", "road PSD G0 = 1.25e+5 (rough), 1.25e+6 (smooth)",
     "G0 = 1.25e-5 (rough), 1.25e-6 (smooth)", "the exponents are negative", true,
     "the exponents of Gillespie's road levels G0 are negative (the course notes print them "
     "positive)"},
    {"road", "Dayal / Gillespie notes", "nu0 = 0.5 cycle/ft", "nu0 = 0.05 cycle/ft",
     "0.5 cycle/ft is implausible for bituminous roads; 0.05 is the usual value", true,
     "the break wavenumber of Gillespie's roads is the usual value for bituminous roads, a "
     "tenth of the course notes' value"},
    {"road", "Dayal / Gillespie notes", "road acceleration PSD grows with the square of speed",
     "at a fixed temporal frequency it grows about linearly with speed",
     "the square law holds for a fixed wavelength, not a fixed frequency", false, NULL},
    {"road", "LMV thesis", "ISO 8608 classes B, C, D: 64.75, 128.5, 192.25 e-6 m^3",
     "4, 16, 64 e-6 m^3", "each ISO class is 4 times the one before", false, NULL},
    {"pitch", "Wiegand slides, slide 99", "bounce node X2 = -19.84 ft",
     "X2 = -20.41 ft (exact)",
     "-19.84 ft comes from the approximate w2; the exact node is the same point as slide 100's "
     "s = 20.41 ft", false, NULL},
    {"pitch", "Wiegand slides, slide 101", "frequencies about H and J: 2.06 and 1.64 cps",
     "1.457 and 1.157 Hz, equal to f1 and f2",
     "the factor 2 on kf and kr double-counts: they are already axle rates (slide 97), so the "
     "printed values are sqrt(2) too high", true,
     "the frequencies about the conjugate points are f1 and f2 of the bounce and pitch modes; "
     "the course's factor 2 on the axle rates kf and kr counts them twice and gives values "
     "sqrt(2) too high"},
    {"pitch", "Wiegand slides, slide 103",
     "the conjugate centres of percussion play no role",
     "they are always the nodes of the two principal modes (X1 X2 = -K^2)",
     "DI = 1 puts them on the axles", false, NULL},
    {"modes", "7-DOF paper, tables 1 and 2",
     "pitch inertia 1000 vs 1094, rear spring 8650 vs 15000, rear damper 802 vs 856",
     "the results use the rear spring 8650", "the two tables disagree", false, NULL},
    {"modes", "7-DOF paper, results", "front wheel mode at 10.03 Hz; bounce 1.24 Hz",
     "at least 10.10 Hz; bounce about 1.30 Hz",
     "ks 15000, kt 150000, 41 kg cannot give less than 10.10 Hz, and no reading of the tables "
     "gives 1.24 Hz", false, NULL},
    {"modes", "7-DOF paper, results", "damped frequencies",
     "|lambda| for body modes and Im(lambda) for wheel modes are different quantities",
     "the paper mixes them; flatride reports both", false, NULL},
    {"step", "Jonjo & Nyalloma, tables 1 and 3", "baseline Cs 1000, Kt 190000",
     "Cs 1500, Kt 150000", "table 1 is not the baseline its results use", false, NULL},
    {"step", "Jonjo & Nyalloma, table 3", "row 7 wheel deflection as printed", "0.0461",
     "rows that should be identical differ (-2.969 vs -2.959; -0.115 vs -0.1115)", false, NULL},
    {"lmv", "LMV thesis", "2-DOF frequencies from the simple 1-DOF formulas",
     "1.428 and 10.437 Hz for the Clio (2-DOF)", "the thesis used the 1-DOF formulas", false, NULL},
    {"lmv", "LMV thesis", "laden damping ratio 0.2 with Cs 275", "0.1375",
     "the ratio follows from Cs / (2 sqrt(Ks Ms))", false, NULL},
    {"lmv", "LMV thesis, appendix F", "transfer function numerator as printed",
     "[Kt Cs, Kt Ks]", "the numerator of the road-to-body transfer function", false, NULL},
};

size_t fr_errata_count(void)
{
    return sizeof errata / sizeof errata[0];
}

const fr_erratum *fr_erratum_at(size_t i)
{
    return i < fr_errata_count() ? &errata[i] : NULL;
}
