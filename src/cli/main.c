/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>

#include "flatride_config.h"

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "--version") == 0) {
        printf("flatride %s\n", FLATRIDE_VERSION);
        return 0;
    }
    fprintf(stderr, "flatride: usage: flatride --version\n");
    return 2;
}
