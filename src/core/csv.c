/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV cells (RFC 4180 quoting), shared by every CSV writer: datasets, comparisons, sweeps. */
#include <string.h>

#include "flatride/dataset.h"

static bool needs_quotes(const char *s)
{
    return s && strpbrk(s, ",\"\r\n") != NULL;
}

static void append_escaped(fr_strbuf *sb, const char *s)
{
    for (const char *p = s; *p; p++) {
        if (*p == '"')
            fr_strbuf_append_char(sb, '"');
        fr_strbuf_append_char(sb, *p);
    }
}

void fr_csv_field(fr_strbuf *sb, const char *s)
{
    if (!needs_quotes(s)) {
        fr_strbuf_append(sb, s);
        return;
    }
    fr_strbuf_append_char(sb, '"');
    append_escaped(sb, s);
    fr_strbuf_append_char(sb, '"');
}

void fr_csv_header(fr_strbuf *sb, const char *name, const char *unit)
{
    bool with_unit = unit && unit[0];
    bool quote = needs_quotes(name) || (with_unit && needs_quotes(unit));
    if (quote)
        fr_strbuf_append_char(sb, '"');
    append_escaped(sb, name);
    if (with_unit) {
        fr_strbuf_append(sb, " [");
        append_escaped(sb, unit);
        fr_strbuf_append_char(sb, ']');
    }
    if (quote)
        fr_strbuf_append_char(sb, '"');
}
