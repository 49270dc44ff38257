/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The SVG and PDF of every catalogue figure are the same chart as its PNG: each figure's
 * display list is drawn by the OSMesa renderer and written through cairo as SVG and PDF; the
 * SVG is rasterised by rsvg-convert and the PDF by pdftoppm at the PNG's size, and each
 * raster must match the OSMesa PNG with a mean SSIM of at least MIN_SSIM (luma, 11x11
 * Gaussian windows, src/check/ssim.c). The SVG must be valid XML (xmllint), the PDF must
 * have every font embedded (pdffonts) and its text extractable (pdftotext), and both must
 * come out byte-identical when written twice.
 *
 * Figures are drawn at half their standard size (to keep the run short); the compact layouts
 * of small figures are part of the catalogue too. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "flatride/check.h"
#include "flatride/dataset.h"
#include "flatride/fileio.h"
#include "flatride/image.h"
#include "flatride/pipeline.h"
#include "flatride/render.h"
#include "flatride/vector.h"
#include "flatride/vehicle.h"
#include "flatride_config.h"

/* Measured on the development machine (Debian 12: Mesa 22.3 llvmpipe, cairo 1.16, librsvg
 * 2.54, poppler 22.12) at 800 x 500: SVG 0.978-0.993 (lowest random-response), PDF
 * 0.961-0.989 (lowest step-half: poppler draws thin curves a little heavier). Hinted PNG
 * glyphs against unhinted outlines make up most of the difference. */
static const double MIN_SSIM = 0.95;

static bool have_tool(const char *name)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "command -v %s >/dev/null 2>&1", name);
    return system(cmd) == 0;
}

static fr_check_image view(const fr_image *img)
{
    return (fr_check_image){.width_px = img->width_px, .height_px = img->height_px,
                            .stride_bytes = img->stride_bytes, .rgb = img->pixels};
}

static int run(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int run(const char *fmt, ...)
{
    char cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    return system(cmd);
}

/* Read a whole file (the caller frees). */
static char *slurp(const char *path, size_t *len)
{
    fr_error err = {0};
    char *data = NULL;
    if (fr_file_read(path, 64u << 20, &data, len, &err) != FR_OK)
        fail_msg("%s", err.message);
    return data;
}

static double raster_ssim(const char *png_path, const fr_image *ref)
{
    fr_error err = {0};
    fr_image *img = NULL;
    if (fr_png_read(png_path, &img, &err) != FR_OK)
        fail_msg("%s", err.message);
    if (img->width_px != ref->width_px || img->height_px != ref->height_px)
        fail_msg("%s is %dx%d, the PNG %dx%d", png_path, img->width_px, img->height_px,
                 ref->width_px, ref->height_px);
    fr_check_image a = view(ref), b = view(img);
    double mean = 0, worst = 0;
    if (fr_check_ssim(&a, &b, &mean, &worst, &err) != FR_OK)
        fail_msg("%s", err.message);
    fr_image_destroy(img);
    return mean;
}

static void every_figure_matches_its_png(void **state)
{
    (void)state;
    const char *tools[] = {"rsvg-convert", "pdftoppm", "pdffonts", "pdftotext", "xmllint"};
    for (size_t i = 0; i < sizeof tools / sizeof tools[0]; i++)
        if (!have_tool(tools[i])) {
            print_message("%s not found: skipped (apt-get install -y librsvg2-bin "
                          "poppler-utils libxml2-utils)\n", tools[i]);
            skip();
        }
    fr_error err = {0};
    fr_renderer_options o = {.fonts_dir = FLATRIDE_STAGE_DATA_DIR "/fonts"};
    fr_renderer *r = fr_renderer_create(&o, &err);
    if (!r) {
        print_message("no renderer (%s): skipped\n", err.message);
        skip();
    }
    const fr_fontset *fs = fr_renderer_fontset(r);
    fr_vector_writer *w = fr_vector_writer_create(fs, &err);
    assert_non_null(w);
    fr_image *png = fr_image_create(1, 1, &err);
    assert_non_null(png);
    char dir[] = "/tmp/flatride-vector.XXXXXX";
    assert_non_null(mkdtemp(dir));
    double worst_svg = 1, worst_pdf = 1;
    const char *worst_svg_name = "", *worst_pdf_name = "";
    int n_figures = 0;
    /* the limit must be able to fail: the previous figure's SVG against this figure's PNG */
    char prev_svg_png[512] = "";
    int prev_w = 0, prev_h = 0;
    double best_wrong = -1;
    for (size_t i = 0; i < fr_catalogue_count(); i++) {
        const fr_figure_def *def = fr_catalogue_at(i);
        if (def->kind != FR_ITEM_FIGURE)
            continue;
        fr_vehicle *v = fr_vehicle_load_builtin(def->default_vehicle, &err);
        assert_non_null(v);
        fr_item_request req = {.def = def, .vehicle = v, .width_lpx = def->width_lpx / 2,
                               .height_lpx = def->height_lpx / 2};
        fr_drawlist *dl = NULL;
        fr_dataset *data = NULL;
        if (fr_item_layout(fs, &req, &dl, &data, NULL, NULL, NULL, &err) != FR_OK)
            fail_msg("%s: %s", def->name, err.message);
        if (fr_renderer_draw(r, dl, png, &err) != FR_OK)
            fail_msg("%s: %s", def->name, err.message);
        char svg[512], pdf[512], svg_png[512], pdf_base[512], pdf_png[512];
        snprintf(svg, sizeof svg, "%s/%s.svg", dir, def->name);
        snprintf(pdf, sizeof pdf, "%s/%s.pdf", dir, def->name);
        snprintf(svg_png, sizeof svg_png, "%s/%s.svg.png", dir, def->name);
        snprintf(pdf_base, sizeof pdf_base, "%s/%s.pdf", dir, def->name);
        snprintf(pdf_png, sizeof pdf_png, "%s/%s.pdf.png", dir, def->name);
        fr_vector_options vo = {.title = def->name, .creator = "flatride test"};
        if (fr_vector_write(w, dl, FR_VECTOR_SVG, &vo, svg, &err) != FR_OK ||
            fr_vector_write(w, dl, FR_VECTOR_PDF, &vo, pdf, &err) != FR_OK)
            fail_msg("%s: %s", def->name, err.message);

        /* the same display list gives the same bytes */
        fr_strbuf again = {0};
        size_t len;
        for (int f = 0; f < 2; f++) {
            char *first = slurp(f ? pdf : svg, &len);
            fr_strbuf_reset(&again);
            assert_int_equal(fr_vector_render(w, dl, f ? FR_VECTOR_PDF : FR_VECTOR_SVG, &vo,
                                              &again, &err), FR_OK);
            if (again.len != len || memcmp(again.data, first, len) != 0)
                fail_msg("%s: the %s differs when written twice", def->name,
                         f ? "PDF" : "SVG");
            free(first);
        }
        fr_strbuf_free(&again);

        int W = png->width_px, H = png->height_px;
        assert_int_equal(run("rsvg-convert -w %d -h %d -b white -o '%s' '%s'", W, H, svg_png,
                             svg), 0);
        /* pdftoppm appends .png to the output root */
        assert_int_equal(run("pdftoppm -png -singlefile -scale-to-x %d -scale-to-y %d '%s' "
                             "'%s'", W, H, pdf, pdf_base), 0);
        double s_svg = raster_ssim(svg_png, png), s_pdf = raster_ssim(pdf_png, png);
        if (prev_svg_png[0] && prev_w == W && prev_h == H) {
            double wrong = raster_ssim(prev_svg_png, png);
            if (wrong > best_wrong)
                best_wrong = wrong;
        }
        snprintf(prev_svg_png, sizeof prev_svg_png, "%s", svg_png);
        prev_w = W, prev_h = H;
        print_message("%-22s %4dx%-4d SSIM svg %.4f pdf %.4f\n", def->name, W, H, s_svg, s_pdf);
        if (s_svg < worst_svg)
            worst_svg = s_svg, worst_svg_name = def->name;
        if (s_pdf < worst_pdf)
            worst_pdf = s_pdf, worst_pdf_name = def->name;
        n_figures++;
        fr_dataset_destroy(data);
        fr_drawlist_destroy(dl);
        fr_vehicle_destroy(v);
    }
    print_message("%d figures; lowest SSIM: svg %.4f (%s), pdf %.4f (%s); limit %.2f\n",
                  n_figures, worst_svg, worst_svg_name, worst_pdf, worst_pdf_name, MIN_SSIM);
    assert_true(n_figures >= 20);
    /* neighbouring catalogue entries are often one family (gain-damping beside
     * gain-tire-damping): even the most alike pair of different charts must score below */
    print_message("the most alike pair of different figures: SSIM %.4f\n", best_wrong);
    assert_true(best_wrong > 0 && best_wrong < MIN_SSIM);
    /* every SVG well-formed; every PDF with fonts, all embedded (pdffonts' "emb" column) */
    assert_int_equal(run("xmllint --noout '%s'/*.svg", dir), 0);
    assert_int_equal(run("for f in '%s'/*.pdf; do pdffonts \"$f\" | awk -v f=\"$f\" "
                         "'NR>2 && $(NF-4)!=\"yes\"{bad=1} NR>2{n++} "
                         "END{if (bad || n==0) print f \": font not embedded\"; "
                         "exit bad || n==0}' || exit 1; done", dir), 0);
    /* text stays text: every PDF has extractable words, the gain chart its own title */
    assert_int_equal(run("for f in '%s'/*.pdf; do [ -n \"$(pdftotext \"$f\" - | tr -d "
                         "'[:space:]')\" ] || { echo \"$f: no text\"; exit 1; }; done", dir), 0);
    assert_int_equal(run("pdftotext '%s/gain.pdf' - | grep -q 'Quarter-car transmissibility'",
                         dir), 0);
    assert_true(worst_svg >= MIN_SSIM);
    assert_true(worst_pdf >= MIN_SSIM);
    run("rm -rf '%s'", dir);
    fr_image_destroy(png);
    fr_vector_writer_destroy(w);
    fr_renderer_destroy(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_figure_matches_its_png),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
