/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "flatride/clock.h"

#include <time.h>

double fr_clock_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}
