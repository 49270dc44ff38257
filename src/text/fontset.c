/* SPDX-License-Identifier: GPL-3.0-or-later */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatride/fileio.h"
#include "flatride/hash.h"
#include "text_internal.h"

#include FT_DRIVER_H
#include FT_MODULE_H

/* Hinting settings that change glyph bitmaps, set in code so that FREETYPE_PROPERTIES in the
 * environment (read by FT_Init_FreeType) cannot change a figure: the TrueType bytecode
 * interpreter version (35 and 40 hint DejaVu differently), and stem darkening and the
 * hinting engine of the drivers that have them (fonts other than DejaVu may use them). The
 * renderer fingerprint names these values. */
#define FR_FT_PINNED "TrueType interpreter 40, no stem darkening, Adobe CFF engine"
static fr_status pin_hinting(FT_Library lib, fr_error *err)
{
    FT_UInt interpreter = TT_INTERPRETER_VERSION_40;
    FT_Bool no_darkening = 1;
    FT_UInt engine = FT_HINTING_ADOBE;
    FT_Int darkening[8] = {500, 400, 1000, 275, 1667, 275, 2333, 0}; /* FreeType's defaults */
    if (FT_Property_Set(lib, "truetype", "interpreter-version", &interpreter))
        return fr_error_set(err, FR_ERR_RENDER,
                            "FreeType lacks the v40 TrueType interpreter (figures would differ)");
    /* The autofitter and CFF-family drivers are optional modules: absent ones are not used
     * by any font flatride can load, so their settings are set where they exist. */
    static const char *const darkening_modules[] = {"autofitter", "cff", "type1", "t1cid"};
    for (size_t i = 0; i < sizeof darkening_modules / sizeof darkening_modules[0]; i++) {
        FT_Property_Set(lib, darkening_modules[i], "no-stem-darkening", &no_darkening);
        FT_Property_Set(lib, darkening_modules[i], "darkening-parameters", darkening);
    }
    static const char *const engine_modules[] = {"cff", "type1", "t1cid"};
    for (size_t i = 0; i < sizeof engine_modules / sizeof engine_modules[0]; i++)
        FT_Property_Set(lib, engine_modules[i], "hinting-engine", &engine);
    return FR_OK;
}

static const char *const role_names[FR_FONT_STYLE_COUNT] = {"regular", "bold"};

enum { MANIFEST_MAX_BYTES = 64 * 1024 };

typedef struct manifest_entry {
    char file[256];
    char sha256[FR_SHA256_HEX];
    int line;
} manifest_entry;

static int role_of(const char *name)
{
    for (int i = 0; i < FR_FONT_STYLE_COUNT; i++)
        if (strcmp(name, role_names[i]) == 0)
            return i;
    return -1;
}

/* Parse "role file sha256" lines; '#' starts a comment line; blank lines are fine. */
static fr_status parse_manifest(const char *path, char *text,
                                manifest_entry entries[FR_FONT_STYLE_COUNT], fr_error *err)
{
    int line_no = 0;
    for (char *line = text; line && *line;) {
        char *next = strchr(line, '\n');
        if (next)
            *next++ = '\0';
        line_no++;
        char role[64], file[256], sha[128], extra[8];
        char *p = line;
        while (*p == ' ' || *p == '\t' || *p == '\r')
            p++;
        if (*p == '\0' || *p == '#') {
            line = next;
            continue;
        }
        int got = sscanf(p, "%63s %255s %127s %7s", role, file, sha, extra);
        if (got != 3)
            return fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                   "expected \"role file sha256\"");
        int r = role_of(role);
        if (r < 0)
            return fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                   "unknown font role \"%s\" (expected regular or bold)", role);
        if (entries[r].line)
            return fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                   "font role \"%s\" given twice (first on line %d)", role,
                                   entries[r].line);
        if (strlen(sha) != 64 || strspn(sha, "0123456789abcdef") != 64)
            return fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                   "sha256 must be 64 lower-case hex digits");
        if (strchr(file, '/'))
            return fr_error_set_at(err, FR_ERR_INPUT, path, line_no,
                                   "font file \"%s\" must be a plain name in the fonts directory",
                                   file);
        snprintf(entries[r].file, sizeof entries[r].file, "%s", file);
        memcpy(entries[r].sha256, sha, FR_SHA256_HEX);
        entries[r].line = line_no;
        line = next;
    }
    for (int r = 0; r < FR_FONT_STYLE_COUNT; r++)
        if (!entries[r].line)
            return fr_error_set_at(err, FR_ERR_INPUT, path, 0, "no \"%s\" font listed",
                                   role_names[r]);
    return FR_OK;
}

fr_fontset *fr_fontset_load(const char *fonts_dir, fr_error *err)
{
    char path[4096];
    if (!fonts_dir || (size_t)snprintf(path, sizeof path, "%s/fonts.manifest", fonts_dir) >=
                          sizeof path) {
        fr_error_set(err, FR_ERR_USAGE, "fonts directory missing or path too long");
        return NULL;
    }
    char *text = NULL;
    size_t len = 0;
    if (fr_file_read_regular(path, MANIFEST_MAX_BYTES, &text, &len, err) != FR_OK)
        return NULL;
    manifest_entry entries[FR_FONT_STYLE_COUNT];
    memset(entries, 0, sizeof entries);
    fr_status st = parse_manifest(path, text, entries, err);
    free(text);
    if (st != FR_OK)
        return NULL;

    fr_fontset *fs = calloc(1, sizeof *fs);
    fontset_state *s = fs ? calloc(1, sizeof *s) : NULL;
    if (!s) {
        free(fs);
        fr_error_set(err, FR_ERR_NOMEM, "out of memory loading fonts");
        return NULL;
    }
    fs->st = s;
    if (FT_Init_FreeType(&s->library)) {
        fr_error_set(err, FR_ERR_RENDER, "FreeType initialisation failed");
        fr_fontset_destroy(fs);
        return NULL;
    }
    if (pin_hinting(s->library, err) != FR_OK) {
        fr_fontset_destroy(fs);
        return NULL;
    }
    FT_Int major, minor, patch;
    FT_Library_Version(s->library, &major, &minor, &patch);
    snprintf(fs->freetype_version, sizeof fs->freetype_version, "FreeType %d.%d.%d (%s)", major,
             minor, patch, FR_FT_PINNED);

    size_t fp_len = 0;
    for (int r = 0; r < FR_FONT_STYLE_COUNT; r++) {
        char file_path[4400], hex[FR_SHA256_HEX];
        snprintf(file_path, sizeof file_path, "%s/%s", fonts_dir, entries[r].file);
        if (fr_sha256_file_hex(file_path, hex, err) != FR_OK) {
            fr_error_prefix(err, "%s:%d", path, entries[r].line);
            fr_fontset_destroy(fs);
            return NULL;
        }
        if (strcmp(hex, entries[r].sha256) != 0) {
            fr_error_set_at(err, FR_ERR_INPUT, path, entries[r].line,
                            "sha256 of %s is %s, manifest expects %s", file_path, hex,
                            entries[r].sha256);
            fr_fontset_destroy(fs);
            return NULL;
        }
        FT_Error fe = FT_New_Face(s->library, file_path, 0, &s->faces[r].face);
        if (fe) {
            s->faces[r].face = NULL;
            fr_error_set_at(err, FR_ERR_INPUT, path, entries[r].line,
                            "FreeType cannot open %s (error %d)", file_path, fe);
            fr_fontset_destroy(fs);
            return NULL;
        }
        if (!FT_IS_SCALABLE(s->faces[r].face)) {
            fr_error_set_at(err, FR_ERR_INPUT, path, entries[r].line,
                            "%s is not a scalable font", file_path);
            fr_fontset_destroy(fs);
            return NULL;
        }
        memcpy(fs->file_path[r], file_path, sizeof file_path);
        fp_len += (size_t)snprintf(fs->fingerprint + fp_len, sizeof fs->fingerprint - fp_len,
                                   "%s%s:%s", r ? ";" : "", entries[r].file, hex);
    }
    return fs;
}

void fr_fontset_destroy(fr_fontset *fs)
{
    if (!fs)
        return;
    if (fs->st) {
        for (int r = 0; r < FR_FONT_STYLE_COUNT; r++)
            if (fs->st->faces[r].face)
                FT_Done_Face(fs->st->faces[r].face);
        if (fs->st->library)
            FT_Done_FreeType(fs->st->library);
        free(fs->st);
    }
    free(fs);
}

const char *fr_fontset_fingerprint(const fr_fontset *fs) { return fs->fingerprint; }
const char *fr_fontset_freetype_version(const fr_fontset *fs) { return fs->freetype_version; }

const char *fr_fontset_file(const fr_fontset *fs, fr_font_style font)
{
    if ((int)font < 0 || font >= FR_FONT_STYLE_COUNT)
        return NULL;
    return fs->file_path[font];
}

int32_t fr_text_size_26_6(float size_px)
{
    if (!(size_px > 0))
        return 0;
    if (size_px > 4096)
        size_px = 4096;
    int32_t s = (int32_t)(size_px * 64.0f + 0.5f);
    return s < 1 ? 1 : s;
}

fr_status fr_text_face_at_size(const fr_fontset *fs, fr_font_style font, int32_t size_26_6,
                               FT_Face *face_out, fr_error *err)
{
    if ((int)font < 0 || font >= FR_FONT_STYLE_COUNT)
        return fr_error_set(err, FR_ERR_INPUT, "unknown font style %d", (int)font);
    if (size_26_6 <= 0)
        return fr_error_set(err, FR_ERR_INPUT, "text size must be > 0 px");
    face_state *f = &fs->st->faces[font];
    if (f->current_size_26_6 != size_26_6) {
        FT_Error fe = FT_Set_Char_Size(f->face, 0, size_26_6, 72, 72);
        if (fe)
            return fr_error_set(err, FR_ERR_RENDER, "FreeType cannot set size %.2f px (error %d)",
                                size_26_6 / 64.0, fe);
        f->current_size_26_6 = size_26_6;
    }
    *face_out = f->face;
    return FR_OK;
}
