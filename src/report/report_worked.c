/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * The worked numbers of the report, computed from the model (not read back from figures), so
 * that the text, the equations and the headlines all show the same values: quarter-car
 * frequencies and damping, road shock, and bounce/pitch (slides 97-104).
 * Equations are MathML (Chromium renders it without scripts). Only numbers produced here go
 * into the MathML; no vehicle text ever does.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flatride/pitch.h"
#include "flatride/quarter.h"
#include "flatride/title.h"
#include "flatride/vehicle.h"
#include "flatride/units.h"
#include "report_private.h"

#define M_SUB(b, s) "<msub><mi>" b "</mi><mi>" s "</mi></msub>"
/* An equation inside a paragraph: MathML between the markers rp_para_html knows. */
#define MATH_IN(mathml) RP_MATH_OPEN "<math>" mathml "</math>" RP_MATH_CLOSE
#define MS M_SUB("m", "s")
#define MUS M_SUB("m", "us")
#define KS M_SUB("k", "s")
#define KT M_SUB("k", "t")
#define INV_2PI "<mfrac><mn>1</mn><mrow><mn>2</mn><mi>\xcf\x80</mi></mrow></mfrac>"

typedef struct worked {
    fr_mval *steps;
} worked;

/* "1.18 Hz" -> <mn>1.18</mn><mtext> Hz</mtext>. */
static void append_value(fr_strbuf *sb, const char *value)
{
    const char *space = strchr(value, ' ');
    if (!space) {
        fr_strbuf_appendf(sb, "<mn>%s</mn>", value);
        return;
    }
    fr_strbuf_appendf(sb, "<mn>%.*s</mn><mspace width=\"0.2em\"/><mtext>%s</mtext>",
                      (int)(space - value), value, space + 1);
}

/* One step: lhs = rhs = value, with a sentence explaining it. rhs may be NULL. */
static void step(worked *w, const char *lhs, const char *rhs, const char *value,
                 const char *note)
{
    fr_strbuf sb = {0};
    /* display style without block layout: MathML's displaystyle, not the MathML Core CSS
     * (display: inline math; math-style: normal) that HTML checkers do not know yet */
    fr_strbuf_appendf(&sb, "<math displaystyle=\"true\"><mrow>%s<mo>=</mo>", lhs);
    if (rhs)
        fr_strbuf_appendf(&sb, "%s<mo>=</mo>", rhs);
    append_value(&sb, value);
    fr_strbuf_append(&sb, "</mrow></math>");
    fr_mval *o = fr_mval_object();
    fr_mval_set_string(o, "math", fr_strbuf_cstr(&sb));
    fr_mval_set_string(o, "note", note);
    /* the note as HTML: its text escaped, its equations (MATH_IN, built here) MathML */
    fr_strbuf nh = {0};
    rp_para_html(note, &nh);
    fr_mval_set_string(o, "note_html", fr_strbuf_cstr(&nh));
    fr_strbuf_free(&nh);
    fr_mval_append(w->steps, o);
    fr_strbuf_free(&sb);
}

static void para(fr_mval *section, const char *text)
{
    fr_mval *paras = (fr_mval *)fr_mval_get(section, "paras");
    if (!paras) {
        paras = fr_mval_list();
        fr_mval_set(section, "paras", paras);
    }
    fr_mval_append(paras, fr_mval_string(text));
}

static void bullet(fr_mval *section, const char *text)
{
    fr_mval *b = (fr_mval *)fr_mval_get(section, "bullets");
    if (!b) {
        b = fr_mval_list();
        fr_mval_set(section, "bullets", b);
    }
    if (fr_mval_length(b) < 3)
        fr_mval_append(b, fr_mval_string(text));
}

static worked start(fr_mval *section, const char *title)
{
    fr_mval *o = fr_mval_object();
    fr_mval_set_string(o, "title", title);
    /* its own id (worked-quarter), so that its box can be named by its title in the report
     * and on its slide alike */
    const char *id = fr_mval_str(fr_mval_get(section, "id"));
    char anchor[64];
    snprintf(anchor, sizeof anchor, "worked-%s", id ? id : "example");
    fr_mval_set_string(o, "anchor", anchor);
    worked w = {fr_mval_list()};
    fr_mval_set(o, "steps", w.steps);
    fr_mval_set(section, "worked", o);
    return w;
}

#define SI(kind, value, buf) rp_fmt_si(v, kind, value, 4, buf, sizeof buf)

fr_status rp_worked_quarter(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err)
{
    fr_quarter_car q;
    fr_quarter_freqs f;
    if (fr_vehicle_quarter_car(v, &q, err) != FR_OK || fr_quarter_frequencies(&q, &f, err) != FR_OK)
        return err->status;
    char ms[64], mus[64], ks[64], kt[64], rr[64], fs1[64], fs2[64], fs3[64], fs4[64], hop[64],
        cc[64], zeta[64], dst[64], text[2048];
    SI(FR_KIND_MASS, q.sprung_mass_kg, ms);
    SI(FR_KIND_MASS, q.unsprung_mass_kg, mus);
    SI(FR_KIND_STIFFNESS, q.spring_rate_n_per_m, ks);
    SI(FR_KIND_STIFFNESS, q.tire_rate_n_per_m, kt);
    SI(FR_KIND_STIFFNESS, f.ride_rate_n_per_m, rr);
    rp_fmt_si(v, FR_KIND_FREQUENCY, f.sprung_simple_hz, 3, fs1, sizeof fs1);
    rp_fmt_si(v, FR_KIND_FREQUENCY, f.sprung_intermediate_hz, 3, fs2, sizeof fs2);
    rp_fmt_si(v, FR_KIND_FREQUENCY, f.sprung_exact_hz, 3, fs3, sizeof fs3);
    rp_fmt_si(v, FR_KIND_FREQUENCY, f.sprung_eigen_hz, 3, fs4, sizeof fs4);
    rp_fmt_si(v, FR_KIND_FREQUENCY, f.hop_eigen_hz, 3, hop, sizeof hop);
    double c_crit = fr_critical_damping(q.spring_rate_n_per_m, q.sprung_mass_kg);
    SI(FR_KIND_DAMPING, c_crit, cc);
    rp_fmt(fr_quarter_damping_ratio(&q), 3, zeta, sizeof zeta);
    SI(FR_KIND_LENGTH, f.static_deflection_m, dst);

    snprintf(text, sizeof text,
             "The quarter car carries %s of sprung mass on a %s spring, with %s of unsprung "
             "mass on a %s tire. The simple formula, "
             MATH_IN(M_SUB("f", "s") "<mo>=</mo>" INV_2PI "<msqrt><mfrac>" KS MS
                     "</mfrac></msqrt>") ", treats the tire as rigid; the intermediate one puts "
             "spring and tire in series, "
             MATH_IN("<mi>RR</mi><mo>=</mo><mfrac><mrow>" KS KT "</mrow><mrow>" KS "<mo>+</mo>"
                     KT "</mrow></mfrac>") "; the exact route iterates the x "
             "factor. All three are checked against the eigenvalues of the two-mass model.",
             ms, ks, mus, kt);
    para(section, text);
    worked w = start(section, "Natural frequencies, three ways");
    step(&w, M_SUB("f", "s") "<mtext>(simple)</mtext>",
         INV_2PI "<msqrt><mfrac>" KS MS "</mfrac></msqrt>", fs1, "tire taken as rigid");
    step(&w, "<mi>RR</mi>", "<mfrac><mrow>" KS KT "</mrow><mrow>" KS "<mo>+</mo>" KT
                            "</mrow></mfrac>", rr, "ride rate: spring and tire in series");
    step(&w, M_SUB("f", "s") "<mtext>(intermediate)</mtext>",
         INV_2PI "<msqrt><mfrac><mi>RR</mi>" MS "</mfrac></msqrt>", fs2,
         "the usual design value");
    char xf[32], note[160];
    rp_fmt(f.x_factor, 4, xf, sizeof xf);
    snprintf(note, sizeof note, "x-factor iteration, " MATH_IN("<mi>x</mi><mo>=</mo><mn>%s</mn>"),
             xf);
    step(&w, M_SUB("f", "s") "<mtext>(exact)</mtext>",
         INV_2PI "<msqrt><mfrac><mrow>" KT "<mi>x</mi></mrow>" MUS "</mfrac></msqrt>", fs3, note);
    step(&w, M_SUB("f", "s") "<mtext>(2-DOF)</mtext>", NULL, fs4,
         "lower eigenfrequency of the two-mass model: the independent check");
    step(&w, M_SUB("f", "us"), NULL, hop, "wheel hop: upper root of the 2-DOF quartic");
    step(&w, M_SUB("c", "c"), "<mn>2</mn><msqrt>" KS MS "</msqrt>", cc,
         course_ref ? "critical damping (not the course's "
                      MATH_IN("<mfrac><mrow><mn>4</mn><mi>k</mi></mrow><mi>m</mi></mfrac>") ")"
                    : "critical damping");
    step(&w, "<mi>\xce\xb6</mi>", "<mfrac>" M_SUB("c", "s") M_SUB("c", "c") "</mfrac>", zeta,
         "damping ratio of the corner");
    step(&w, "<mi>\xce\xb4</mi>", "<mfrac><mrow>" MS "<mi>g</mi></mrow>" KS "</mfrac>", dst,
         "static deflection of the suspension");

    fr_guideline g[FR_QUARTER_GUIDELINE_COUNT];
    if (fr_quarter_guidelines(&q, g, NULL) == FR_OK) {
        for (int i = 0; i < FR_QUARTER_GUIDELINE_COUNT; i++) {
            /* the guideline says what its value is: a frequency or a length */
            fr_unit_kind kind = (fr_unit_kind)fr_display_kind_of(g[i].quantity);
            char val[64], lo[64], hi[64];
            rp_fmt_si(v, kind, g[i].value, 3, val, sizeof val);
            rp_fmt_si(v, kind, g[i].low, 3, lo, sizeof lo);
            rp_fmt_si(v, kind, g[i].high, 3, hi, sizeof hi);
            if (isfinite(g[i].high))
                snprintf(text, sizeof text, "%s %s: %s the guideline %s to %s", g[i].name, val,
                         g[i].pass ? "within" : "outside", lo, hi);
            else { /* a minimum only: say the rule and (the course profile) its sources */
                char rule[512];
                fr_title_compose(&g[i].rule, &(fr_title_options){.course_ref = course_ref}, rule,
                                 sizeof rule);
                snprintf(text, sizeof text, "%s %s: %s the guideline of at least %s (%s)",
                         g[i].name, val, g[i].pass ? "meets" : "below", lo, rule);
            }
            char sentence[1024];
            rp_sentence(text, sentence, sizeof sentence);
            bullet(section, sentence);
        }
    }
    double lo = fmin(fmin(f.sprung_simple_hz, f.sprung_intermediate_hz), f.sprung_exact_hz);
    double hi = fmax(fmax(f.sprung_simple_hz, f.sprung_intermediate_hz), f.sprung_exact_hz);
    char spread[32];
    rp_fmt(100.0 * (hi - lo) / f.sprung_eigen_hz, 2, spread, sizeof spread);
    snprintf(text, sizeof text, "Sprung mass %s, wheel hop %s; the formulas differ by %s%%",
             fs4, hop, spread);
    fr_mval_set_string(section, "headline", text);
    return FR_OK;
}

fr_status rp_worked_shock(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err)
{
    fr_quarter_car q;
    if (fr_vehicle_quarter_car(v, &q, err) != FR_OK)
        return err->status;
    fr_study study;
    fr_vehicle_study(v, &study);
    fr_step_shock s;
    if (fr_quarter_step_shock(&q, study.bump_height_m, 0, &s, err) != FR_OK)
        return err->status;
    char h[64], a1[64], a2[64], g1[32], g2[32], t[64], text[2048];
    SI(FR_KIND_LENGTH, study.bump_height_m, h);
    SI(FR_KIND_ACCEL, s.course_accel_m_per_s2, a1);
    SI(FR_KIND_ACCEL, s.peak_accel_m_per_s2, a2);
    rp_fmt(s.course_accel_m_per_s2 / FR_G_M_PER_S2, 3, g1, sizeof g1);
    rp_fmt(s.peak_accel_m_per_s2 / FR_G_M_PER_S2, 3, g2, sizeof g2);
    rp_fmt_si(v, FR_KIND_TIME, s.peak_time_s, 3, t, sizeof t);
    char opening[128];
    snprintf(opening, sizeof opening, "A step of %s in the road", h);
    fr_title_compose(
        &(fr_title){.text = opening, .ref = "slides 23-25",
                    .after = ". The one-mass formula, "
                    MATH_IN(M_SUB("a", "max") "<mo>=</mo><mfrac><mrow>" KS "<mi>h</mi></mrow>" MS
                            "</mfrac>") ", gives the "
                    "largest body acceleration the spring alone can produce; the two-mass "
                    "model, with its damper and tire, gives the peak the body actually sees."},
        &(fr_title_options){.course_ref = course_ref}, text, sizeof text);
    para(section, text);
    worked w = start(section, "Road shock for a step");
    char note[160];
    snprintf(note, sizeof note, "course formula (1-DOF): %s g", g1);
    step(&w, M_SUB("a", "max"), "<mfrac><mrow>" KS "<mi>h</mi></mrow>" MS "</mfrac>", a1, note);
    snprintf(note, sizeof note, "two-mass model: %s g, reached after %s", g2, t);
    step(&w, M_SUB("a", "peak"), NULL, a2, note);
    snprintf(text, sizeof text, "A %s step gives %s g at the body (course formula %s g)", h, g2, g1);
    fr_mval_set_string(section, "headline", text);
    return FR_OK;
}

/* "node 0.57 ft ahead of the c.g.", "node at the c.g." or "no node: pure bounce, its node at
 * infinity" (uncoupled car). */
static void node_phrase(const fr_vehicle *v, double node_m, char *buf, size_t size)
{
    char x[64];
    if (isinf(node_m)) {
        snprintf(buf, size, "no node: pure bounce, its node at infinity");
    } else if (node_m == 0.0) {
        snprintf(buf, size, "node at the c.g.");
    } else {
        rp_fmt_long(v, FR_KIND_LENGTH, fabs(node_m), x, sizeof x);
        snprintf(buf, size, "node %s %s the c.g.", x, node_m > 0 ? "ahead of" : "behind");
    }
}

fr_status rp_worked_pitch(const fr_vehicle *v, bool course_ref, fr_mval *section,
                           fr_error *err)
{
    fr_pitch_plane p;
    fr_pitch_result r;
    if (fr_vehicle_pitch_plane(v, &p, err) != FR_OK || fr_pitch_analyse(&p, &r, err) != FR_OK)
        return err->status;
    const fr_pitch_mode *pm = &r.modes[r.pitch_mode], *bm = &r.modes[r.bounce_mode];
    char a[32], b[64], c[32], k2[64], di[32], fp[32], fb[32], fpa[32], fba[32], xp[64], xb[64],
        al[64], be[64], hr[64], js[64], fh[32], fj[32], beat[32], text[1024];
    rp_fmt(r.a_per_s2, 4, a, sizeof a);
    rp_fmt_long(v, FR_KIND_ACCEL, r.coupling_b_m_per_s2, b, sizeof b);
    rp_fmt(r.c_per_s2, 4, c, sizeof c);
    rp_fmt(r.dynamic_index, 3, di, sizeof di);
    rp_fmt(pm->freq_hz, 4, fp, sizeof fp);
    rp_fmt(bm->freq_hz, 4, fb, sizeof fb);
    rp_fmt(pm->freq_approx_hz, 4, fpa, sizeof fpa);
    rp_fmt(bm->freq_approx_hz, 4, fba, sizeof fba);
    rp_fmt_long(v, FR_KIND_LENGTH, fabs(pm->node_m), xp, sizeof xp);
    rp_fmt_long(v, FR_KIND_LENGTH, fabs(bm->node_m), xb, sizeof xb);
    rp_fmt_long(v, FR_KIND_LENGTH, r.spring_centre_alpha_m, al, sizeof al);
    rp_fmt_long(v, FR_KIND_LENGTH, r.spring_centre_beta_m, be, sizeof be);
    rp_fmt_long(v, FR_KIND_LENGTH, r.percussion_h_m, hr, sizeof hr);
    rp_fmt_long(v, FR_KIND_LENGTH, r.percussion_j_m, js, sizeof js);
    /* an uncoupled car: the bounce node and J lie at infinity, said in words */
    char node_p[96], node_b[96];
    node_phrase(v, pm->node_m, node_p, sizeof node_p);
    node_phrase(v, bm->node_m, node_b, sizeof node_b);
    char js_words[80]; /* prose; the worked step keeps the symbol */
    snprintf(js_words, sizeof js_words, "%s%s", isinf(r.percussion_j_m) ? "at infinity" : js,
             isinf(r.percussion_j_m) ? "" : " behind");
    rp_fmt(r.freq_about_h_hz, 4, fh, sizeof fh);
    rp_fmt(r.freq_about_j_hz, 4, fj, sizeof fj);
    rp_fmt(r.beat_hz, 3, beat, sizeof beat);
    double k2_ft2 = r.radius_gyration_sq_m2;
    rp_fmt_long(v, FR_KIND_LENGTH, sqrt(k2_ft2), k2, sizeof k2);

    char rest[2048];
    snprintf(rest, sizeof rest,
             ". Its bounce and pitch are "
             "coupled unless " MATH_IN("<mi>b</mi><mo>=</mo><mn>0</mn>") "; the dynamic index "
             MATH_IN("<mi>DI</mi><mo>=</mo><mfrac><msup><mi>K</mi><mn>2</mn></msup><mrow>"
                     M_SUB("l", "f") M_SUB("l", "r") "</mrow></mfrac>")
             " says how far apart the two motions are. Here "
             MATH_IN("<mi>DI</mi><mo>=</mo><mn>%s</mn>")
             " and the two principal modes are pitch at %s Hz "
             "(%s) and bounce at %s Hz (%s).%s",
             di, fp, node_p, fb, node_b,
             r.modes_degenerate ? " The two frequencies coincide: the modes are degenerate, and "
                                  "every combination of bounce and pitch is a mode too."
                                : "");
    fr_title_compose(&(fr_title){.text = "The body is a beam on two axle springs",
                                 .ref = "slides 76-104", .after = rest},
                     &(fr_title_options){.course_ref = course_ref}, text, sizeof text);
    para(section, text);
    snprintf(text, sizeof text,
             "The spring centre lies %s behind the front axle and %s ahead of the rear. The "
             "conjugate centres of percussion H (%s ahead of the c.g.) and J (%s) are "
             "the two nodes; the frequencies about them, %s and %s Hz, equal the principal "
             "frequencies. The two motions beat at %s Hz.", al, be, hr, js_words, fh, fj, beat);
    para(section, text);

    worked w = start(section, "Bounce and pitch, worked through");
    char val[64];
    snprintf(val, sizeof val, "%s s\xe2\x81\xbb\xc2\xb2", a); /* s^-2 */
    step(&w, "<mi>a</mi>",
         "<mfrac><mrow>" M_SUB("k", "f") "<mo>+</mo>" M_SUB("k", "r") "</mrow>" M_SUB("M", "s")
         "</mfrac>", val, "bounce stiffness per unit mass");
    step(&w, "<mi>b</mi>",
         "<mfrac><mrow>" M_SUB("k", "r") M_SUB("l", "r") "<mo>\xe2\x88\x92</mo>" M_SUB("k", "f")
         M_SUB("l", "f") "</mrow>" M_SUB("M", "s") "</mfrac>", b,
         "coupling coefficient (uncoupled when "
         MATH_IN("<mi>b</mi><mo>=</mo><mn>0</mn>") ")");
    snprintf(val, sizeof val, "%s s\xe2\x81\xbb\xc2\xb2", c);
    step(&w, "<mi>c</mi>",
         "<mfrac><mrow>" M_SUB("k", "f") "<msubsup><mi>l</mi><mi>f</mi><mn>2</mn></msubsup><mo>+"
         "</mo>" M_SUB("k", "r") "<msubsup><mi>l</mi><mi>r</mi><mn>2</mn></msubsup></mrow>"
         M_SUB("I", "y") "</mfrac>", val, "pitch stiffness per unit pitch inertia "
         MATH_IN(M_SUB("I", "y")));
    step(&w, "<mi>K</mi>", "<msqrt><mfrac>" M_SUB("I", "y") M_SUB("M", "s") "</mfrac></msqrt>", k2,
         "radius of gyration in pitch");
    step(&w, "<mi>DI</mi>",
         "<mfrac><msup><mi>K</mi><mn>2</mn></msup><mrow>" M_SUB("l", "f") M_SUB("l", "r")
         "</mrow></mfrac>", di, "dynamic index ("
         MATH_IN("<mi>DI</mi><mo>=</mo><mn>1</mn>") ": the axles are the conjugate points)");
    char note[200];
    /* the slide 99 approximation is undefined near c = a (DI = 1 and similar): say so */
    if (!isfinite(pm->freq_approx_hz))
        snprintf(fpa, sizeof fpa, "not defined");
    if (!isfinite(bm->freq_approx_hz))
        snprintf(fba, sizeof fba, "not defined");
    snprintf(note, sizeof note, "pitch, exact from the quartic (course approximation %s%s)", fpa,
             isfinite(pm->freq_approx_hz) ? " Hz" : r.approx_undefined ? ": c is too close to a" : "");
    snprintf(val, sizeof val, "%s Hz", fp);
    step(&w, M_SUB("f", "pitch"), NULL, val, note);
    snprintf(note, sizeof note, "bounce, exact (course approximation %s%s)", fba,
             isfinite(bm->freq_approx_hz) ? " Hz" : r.approx_undefined ? ": c is too close to a" : "");
    snprintf(val, sizeof val, "%s Hz", fb);
    step(&w, M_SUB("f", "bounce"), NULL, val, note);
    /* Signed as in Table 8 (+ ahead of the c.g.): b/(w^2 - a) of the bounce mode. */
    char xs[64];
    rp_fmt_long(v, FR_KIND_LENGTH, bm->node_m, xs, sizeof xs);
    snprintf(note, sizeof note, "bounce node, + ahead of the c.g. (%s %s it); the pitch node is "
             "the other root", xb, bm->node_m >= 0 ? "ahead of" : "behind");
    step(&w, M_SUB("X", "bounce"), "<mfrac><mi>b</mi><mrow><msubsup><mi>\xcf\x89</mi><mi>bounce</mi><mn>2</mn></msubsup><mo>"
                           "\xe2\x88\x92</mo><mi>a</mi></mrow></mfrac>", xs, note);
    step(&w, "<mi>\xce\xb1</mi>",
         "<mfrac><mrow>" M_SUB("k", "r") "<mi>l</mi></mrow><mrow>" M_SUB("k", "f") "<mo>+</mo>"
         M_SUB("k", "r") "</mrow></mfrac>", al, "spring centre behind the front axle");
    /* H is the node ahead of the c.g., J the one behind: which mode's node each is depends on
     * the car (the Jaguar's pitch node is ahead; a DI > 1 car's bounce node is). */
    const char *h_mode = pm->node_m >= 0 ? "pitch" : "bounce";
    const char *j_mode = pm->node_m >= 0 ? "bounce" : "pitch";
    snprintf(note, sizeof note, "centre of percussion H, ahead of the c.g. (= the %s node)", h_mode);
    step(&w, "<mi>r</mi>", NULL, hr, note);
    snprintf(note, sizeof note, "centre of percussion J, behind the c.g. (= the %s node)", j_mode);
    step(&w, "<mi>s</mi>", "<mfrac><msup><mi>K</mi><mn>2</mn></msup><mi>r</mi></mfrac>", js,
         note);

    /* Headline: the finding in the course's words (slides 99-104). DI near 1 decouples the
     * motions; close frequencies beat (heterodyne) at f1 - f2. */
    char fp3[32], fb3[32], di2[32];
    rp_fmt(pm->freq_hz, 3, fp3, sizeof fp3);
    rp_fmt(bm->freq_hz, 3, fb3, sizeof fb3);
    rp_fmt(r.dynamic_index, 2, di2, sizeof di2);
    const char *finding = r.dynamic_index > 0.9 && r.dynamic_index < 1.1
                              ? "nearly uncoupled, little heterodyning"
                              : "allows heterodyning";
    snprintf(text, sizeof text, "Pitch %s Hz, bounce %s Hz: DI %s %s (beat %s Hz)", fp3, fb3,
             di2, finding, beat);
    fr_mval_set_string(section, "headline", text);
    snprintf(text, sizeof text, "Pitch mode: %s; bounce mode: %s", node_p, node_b);
    bullet(section, text);
    snprintf(text, sizeof text, "Spring centre %s behind the front axle", al);
    bullet(section, text);
    snprintf(text, sizeof text,
             "Centres of percussion H (%s ahead) and J (%s) are the %s and %s nodes", hr,
             js_words, h_mode, j_mode);
    bullet(section, text);
    return FR_OK;
}
