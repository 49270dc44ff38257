# SPDX-License-Identifier: GPL-3.0-or-later
"""The slide deck as a deck, in chromium (browser_test.py runs these on every deck):

  - fit: at 1280x720 and at 800x450 every slide lies inside the window (scaled to it, 16:9
    kept), nothing on a slide reaches past its right edge, the page never scrolls sideways,
    and one slide shows at a time;
  - keyboard: Home, ArrowRight, Space, ArrowLeft, PageDown, PageUp, End each move to the
    slide they name (one slide, or the first or last), the URL's hash follows, and the slide
    shown carries its number "n / N";
  - type: no text on any slide is smaller than MIN_TEXT_PX, and the body text (bullets, table
    cells, worked examples) no smaller than MIN_BODY_PX, both in CSS px of the 1280x720 slide
    (MathML's scripts are set smaller by their nature and are not counted);
  - audience: no slide's text names a command-line option or a library, and a user's deck
    (not the course car's nor the Jaguar's course-profile deck) quotes no course slide.
"""
import re

MIN_TEXT_PX = 18.0
MIN_BODY_PX = 24.0
FIT_VIEWPORTS = ((1280, 720), (800, 450))

# Names of the libraries flatride is built on, and tool words only a developer needs.
LIBRARY_WORDS = re.compile(
    r"\b(GSL|OSMesa|Mesa|FreeType|libpng|cairo|libinih|inih|cJSON|cmocka|zero-order hold|"
    r"Brent's method|mt19937)\b|(^|[\s(])--[a-z][a-z-]+|\b[a-z_]+\.[ch]\b")
COURSE_SLIDE = re.compile(r"\bslides? \d+", re.I)

FIT_JS = r"""
(() => {
  const W = innerWidth, H = innerHeight, out = [];
  const slides = Array.from(document.querySelectorAll('section.slide'));
  const shown = slides.filter(s => getComputedStyle(s).visibility === 'visible');
  if (shown.length !== 1) out.push(shown.length + ' slides show at once (one expected)');
  if (document.documentElement.scrollWidth > W + 1)
    out.push('the page is ' + document.documentElement.scrollWidth + ' px wide, it scrolls sideways');
  slides.forEach(s => {
    const r = s.getBoundingClientRect();
    if (r.left < -1 || r.top < -1 || r.right > W + 1 || r.bottom > H + 1)
      out.push(s.id + ' is drawn at ' + [r.left, r.top, r.right, r.bottom].map(Math.round) +
               ', outside the ' + W + 'x' + H + ' window');
    else if (Math.abs(r.width / r.height - 16 / 9) > 0.01)
      out.push(s.id + ' is not 16:9');
    else if (Math.max(r.width / W, r.height / H) < 0.98)
      out.push(s.id + ' fills ' + Math.round(100 * Math.max(r.width / W, r.height / H)) +
               '% of the window');
    let wide = null;
    s.querySelectorAll('*').forEach(e => {
      const b = e.getBoundingClientRect();
      if (!wide && b.width > 0 && getComputedStyle(e).display !== 'none' && b.right > r.right + 1)
        wide = e.tagName.toLowerCase() + (e.className ? '.' + e.className : '');
    });
    if (wide) out.push(s.id + ': ' + wide + ' reaches past the right edge');
  });
  return out.slice(0, 12);
})()
"""

# The slide shown: the one at the window's centre, its id and its number.
SHOWN_JS = r"""
(() => {
  const e = document.elementFromPoint(innerWidth / 2, innerHeight / 2);
  const s = e && e.closest('section.slide');
  const n = s && s.querySelector('.slide-foot span:last-child');
  return [s ? s.id : null, n ? n.textContent.trim() : null, location.hash];
})()
"""

FONT_JS = r"""
(() => {
  const out = [], minText = %f, minBody = %f;
  document.querySelectorAll('section.slide').forEach(s => {
    let small = null, smallBody = null;
    s.querySelectorAll('*').forEach(e => {
      if (e.closest('math') && e.tagName.toLowerCase() !== 'math') return;
      if (!e.getClientRects().length) return; /* not rendered (display: none) */
      const own = Array.from(e.childNodes).some(n => n.nodeType === 3 && n.textContent.trim());
      if (!own && e.tagName.toLowerCase() !== 'math') return;
      const px = parseFloat(getComputedStyle(e).fontSize);
      if (px < minText && (!small || px < small[1])) small = [e.tagName.toLowerCase() + (e.className ? '.' + e.className : ''), px];
      if (e.matches('.bullets li, .bullets li *, .slide-main td, .slide-main td *, .worked-title, .steps .eq math') &&
          px < minBody && (!smallBody || px < smallBody[1]))
        smallBody = [e.tagName.toLowerCase(), px];
    });
    if (small) out.push(s.id + ': ' + small[0] + ' text is ' + small[1] + ' px (needs >= ' + minText + ')');
    if (smallBody) out.push(s.id + ': body text (' + smallBody[0] + ') is ' + smallBody[1] + ' px (needs >= ' + minBody + ')');
  });
  return out;
})()
""" % (MIN_TEXT_PX, MIN_BODY_PX)

TEXT_JS = r"""
Array.from(document.querySelectorAll('section.slide')).map(s => {
  const parts = [];
  const walk = e => {
    if (e.nodeType === 3) { parts.push(e.textContent); return; }
    if (e.nodeType !== 1 || getComputedStyle(e).display === 'none') return;
    e.childNodes.forEach(walk);
    parts.push(' ');
  };
  walk(s);
  return [s.id, parts.join('').replace(/\s+/g, ' ')];
})
"""

KEYS = {
    "Home": ("Home", 36, ""), "End": ("End", 35, ""), "ArrowRight": ("ArrowRight", 39, ""),
    "ArrowLeft": ("ArrowLeft", 37, ""), " ": ("Space", 32, " "), "PageDown": ("PageDown", 34, ""),
    "PageUp": ("PageUp", 33, ""),
}


def settle(browser):
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def press(browser, key):
    code, vk, text = KEYS[key]
    for kind in ("keyDown", "keyUp"):
        p = {"type": kind, "key": key, "code": code, "windowsVirtualKeyCode": vk}
        if text and kind == "keyDown":
            p["text"] = text
        browser.send("Input.dispatchKeyEvent", p)
    settle(browser)


def fit_problems(browser):
    out = []
    for w, h in FIT_VIEWPORTS:
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": w, "height": h, "deviceScaleFactor": 1, "mobile": False})
        settle(browser)
        out += ["at %dx%d, %s" % (w, h, p) for p in browser.evaluate(FIT_JS)]
    return out


def keyboard_problems(browser):
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": 1280, "height": 720, "deviceScaleFactor": 1, "mobile": False})
    settle(browser)
    n = browser.evaluate("document.querySelectorAll('section.slide').length")
    out = []
    for key, want in (("Home", 1), ("ArrowRight", 2), (" ", 3), ("ArrowLeft", 2),
                      ("PageDown", 3), ("PageUp", 2), ("End", n), ("Home", 1)):
        press(browser, key)
        sid, number, hash_ = browser.evaluate(SHOWN_JS)
        if sid != "slide-%d" % want or number != "%d / %d" % (want, n):
            out.append("after %s the slide shown is %s numbered %r, expected slide-%d, \"%d / %d\""
                       % (key if key != " " else "Space", sid, number, want, want, n))
        elif hash_ != "#slide-%d" % want:
            out.append("after %s the URL's hash is %r, expected #slide-%d" % (key, hash_, want))
    return out


def font_problems(browser):
    return browser.evaluate(FONT_JS)


def text_problems(browser, users_deck):
    out = []
    for sid, text in browser.evaluate(TEXT_JS):
        m = LIBRARY_WORDS.search(text)
        if m:
            out.append("%s names an option or a library: ...%s..." %
                       (sid, text[max(0, m.start() - 40):m.end() + 20].strip()))
        m = COURSE_SLIDE.search(text) if users_deck else None
        if m:
            out.append("%s, a user's deck, quotes the course: ...%s..." %
                       (sid, text[max(0, m.start() - 40):m.end() + 40].strip()))
    return out


def deck_problems(browser, users_deck):
    """Every deck check above on the deck open in browser (at its first slide)."""
    out = fit_problems(browser)
    out += keyboard_problems(browser)
    out += font_problems(browser)
    out += text_problems(browser, users_deck)
    return out
