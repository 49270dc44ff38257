/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Built-in vehicles "clio" and "lmv": seed 004's Renault Clio and its low-mass version. */
#include "builtin_private.h"

const fr_builtin fr_builtin_clio = {
    "clio",
    "Renault Clio RL 1.1 of the low-mass-vehicle thesis (seed 004)",
    "; Renault Clio RL 1.1, the reference highway vehicle of the low-mass-vehicle thesis.\n"
    "; Source: its Table 4.1 and section 4.1-4.4. Its wheelbase 1.650 m disagrees with\n"
    "; 0.916 + 1.556 = 2.472 m; the two distances are kept and the wheelbase follows them.\n"
    "\n"
    "[vehicle]\n"
    "name = clio\n"
    "title = Renault Clio RL 1.1\n"
    "notes = Reference vehicle of the low-mass-vehicle study (kerb vs laden, static deflection).\n"
    "units = si\n"
    "\n"
    "[quarter]\n"
    "; section 4.1: total sprung mass 672.0 kg, Q-car sprung mass 168.0 kg\n"
    "sprung_mass = 168 kg\n"
    "; section 4.4: a Q-car payload of 63.5 kg gives the 6 in static deflection limit\n"
    "laden_sprung_mass = 231.5 kg\n"
    "; Table 4.1: 38.42 kg at each wheel, 14 900 N/m, 475 N s/m, 150 000 N/m\n"
    "unsprung_mass = 38.42 kg\n"
    "spring_rate = 14900 N/m\n"
    "damping = 475 N*s/m\n"
    "tire_rate = 150000 N/m\n"
    "\n"
    "[body]\n"
    "; section 4.1: kerb weight 8100 N less 4 x 38.42 kg unsprung = 672.0 kg sprung\n"
    "sprung_mass = 672 kg\n"
    "; Table 4.1: pitch inertia 2443.26 (printed \"Kg/m2\")\n"
    "pitch_inertia = 2443.26 kg*m^2\n"
    "; Table 4.1: c.g. to front 0.916 m, to rear 1.556 m\n"
    "cg_to_front = 0.916 m\n"
    "cg_to_rear = 1.556 m\n"
    "\n"
    "[front]\n"
    "spring_rate = 14900 N/m\n"
    "damper = 475 N*s/m\n"
    "tire_rate = 150000 N/m\n"
    "unsprung_mass = 38.42 kg\n"
    "\n"
    "[rear]\n"
    "spring_rate = 14900 N/m\n"
    "damper = 475 N*s/m\n"
    "tire_rate = 150000 N/m\n"
    "unsprung_mass = 38.42 kg\n",
};

const fr_builtin fr_builtin_lmv = {
    "lmv",
    "the low-mass version of the Clio (seed 004 section 4.5: kerb 60 kg, laden 125 kg)",
    "; The low-mass vehicle derived from the Clio in the low-mass-vehicle thesis.\n"
    "; Source: section 4.5: payload 260 kg on a 240 kg sprung mass; per quarter car 60 kg\n"
    "; kerb and 125 kg fully laden; Ks 8000 N/m and Cs 275 N s/m for both (the laden damping\n"
    "; ratio is then 0.1375, not the 0.2 the text states).\n"
    "\n"
    "[vehicle]\n"
    "name = lmv\n"
    "title = Low-mass vehicle (Clio derivative)\n"
    "notes = Kerb vs laden ride of a low-mass vehicle (section 4.5 of the thesis).\n"
    "units = si\n"
    "\n"
    "[quarter]\n"
    "sprung_mass = 60 kg\n"
    "laden_sprung_mass = 125 kg\n"
    "; Table 4.1: unsprung mass and tire as the Clio\n"
    "unsprung_mass = 38.42 kg\n"
    "spring_rate = 8000 N/m\n"
    "damping = 275 N*s/m\n"
    "tire_rate = 150000 N/m\n",
};
