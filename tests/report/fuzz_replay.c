/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs the Mustache fuzz target over its seed corpus without libFuzzer (a plain ctest). */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/fileio.h"
#include "flatride_config.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(void)
{
    const char *dir = FLATRIDE_SOURCE_DIR "/tests/report/corpus/mustache";
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "%s: cannot open the corpus\n", dir);
        return 1;
    }
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        char *text = NULL;
        size_t len = 0;
        fr_error err = {0};
        if (fr_file_read(path, 1 << 20, &text, &len, &err) != FR_OK) {
            fprintf(stderr, "%s\n", err.message);
            closedir(d);
            return 1;
        }
        LLVMFuzzerTestOneInput((const uint8_t *)text, len);
        free(text);
        n++;
    }
    closedir(d);
    printf("replayed %d corpus files\n", n);
    return n > 0 ? 0 : 1;
}
