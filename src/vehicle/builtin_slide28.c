/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Built-in vehicle "slide28": the road-contact example of the course's slide 28. */
#include "builtin_private.h"

const fr_builtin fr_builtin_slide28 = {
    "slide28",
    "the road-contact car of slide 28 (Ws 920 lb, k 193.3 lb/in, Wus 145 lb, 30 mph)",
    "; The road-contact example: how long a dip and how deep a hole a wheel can follow.\n"
    "; Source: Wiegand, \"Automotive vertical dynamics\", slides 26-33, table on slide 28.\n"
    "; The slide gives no tire rate: the wheel is taken on its spring alone.\n"
    "\n"
    "[vehicle]\n"
    "name = slide28\n"
    "title = Slide 28 road-contact car\n"
    "notes = Road contact parameters as the unsprung weight varies (Wiegand, slide 28).\n"
    "units = imperial\n"
    "\n"
    "[quarter]\n"
    "; slide 28: Ws = 920 lb\n"
    "sprung_weight = 920 lb\n"
    "; slide 28: Wus = 145 lb at 0% change\n"
    "unsprung_weight = 145 lb\n"
    "; slide 28: k = 193.3 lb/in\n"
    "spring_rate = 193.3 lb/in\n"
    "\n"
    "[study]\n"
    "; slide 28: \"at 30 mph\"\n"
    "speed = 30 mph\n"
    "; slide 28: Wus x (1 + chg), the eleven rows of the table\n"
    "unsprung_changes = -50, -45, -36, -27, -19, 0, 19, 27, 36, 45, 100 percent\n",
};
