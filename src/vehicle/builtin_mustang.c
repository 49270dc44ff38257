/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Built-in vehicle "mustang": the 5.0 L Mustang of seed 001's worked problems. */
#include "builtin_private.h"

const fr_builtin fr_builtin_mustang = {
    "mustang",
    "5.0 L Mustang (Dayal, after Gillespie: ride rates, frequencies, pitch centres)",
    "; 5.0 L Mustang, the worked problems of Dayal's ride chapter (after Gillespie).\n"
    "; Source: problem 1 (\"Determine the front and rear suspension ride rates for a 5.0 L\n"
    "; Mustang\") gives the rates and tire loads; problem 2 (pitch and bounce centres) repeats\n"
    "; the same car with its ride rates 127 / 92.3 lb/in, wheelbase 100.6 in and dynamic\n"
    "; index 1.1. Rates and loads are per wheel. The tire load stands for the sprung load,\n"
    "; as in the source; no unsprung weight is given.\n"
    "\n"
    "[vehicle]\n"
    "name = mustang\n"
    "title = 5.0 L Mustang\n"
    "notes = Ride rates and natural frequencies; pitch and bounce centres (Dayal, after Gillespie).\n"
    "units = imperial\n"
    "\n"
    "[body]\n"
    "; problem 2: wheelbase = 100.6 in, dynamic index = 1.1\n"
    "wheelbase = 100.6 in\n"
    "dynamic_index = 1.1\n"
    "\n"
    "[front]\n"
    "; problem 1: front suspension rate 143 lb/in, tire rate 1198 lb/in,\n"
    "; front tires loaded to 957 lb\n"
    "spring_rate = 143 lb/in\n"
    "tire_rate = 1198 lb/in\n"
    "corner_weight = 957 lb\n"
    "\n"
    "[rear]\n"
    "; problem 1: rear suspension rate 100 lb/in, rear tires at 730 lb each\n"
    "spring_rate = 100 lb/in\n"
    "tire_rate = 1198 lb/in\n"
    "corner_weight = 730 lb\n",
};
