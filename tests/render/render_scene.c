/* SPDX-License-Identifier: GPL-3.0-or-later */
/* render_scene NAME OUT.png: draws one test scene (used to compare bytes across processes
 * and to look at the output). NAME: orientation, mixed, chart. */
#include <stdio.h>
#include <string.h>

#include "flatride/image.h"
#include "flatride/render.h"
#include "flatride_config.h"
#include "scenes.h"

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: render_scene orientation|mixed|chart OUT.png\n");
        return 2;
    }
    fr_error e;
    fr_error_clear(&e);
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &e);
    fr_image *img = fr_image_create(1, 1, &e);
    if (!r || !img) {
        fprintf(stderr, "render_scene: %s\n", e.message);
        return 1;
    }
    const fr_fontset *fs = fr_renderer_fontset(r);
    fr_drawlist *dl = !strcmp(argv[1], "orientation") ? scene_orientation()
                      : !strcmp(argv[1], "mixed")     ? scene_mixed(fs)
                      : !strcmp(argv[1], "chart")     ? scene_standard_chart(fs, 0)
                                                      : NULL;
    if (!dl) {
        fprintf(stderr, "render_scene: unknown scene %s\n", argv[1]);
        return 2;
    }
    int rc = 0;
    if (fr_renderer_draw(r, dl, img, &e) != FR_OK || fr_png_write(argv[2], img, &e) != FR_OK) {
        fprintf(stderr, "render_scene: %s\n", e.message);
        rc = 1;
    }
    fr_drawlist_destroy(dl);
    fr_image_destroy(img);
    fr_renderer_destroy(r);
    return rc;
}
