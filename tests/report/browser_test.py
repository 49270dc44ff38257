#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Open flatride reports in a real browser (Debian's chromium, headless, no network).

usage: browser_test.py DOCUMENTS_DIR WORK_DIR

Opens every document report_documents.py wrote into DOCUMENTS_DIR (the reports, the slide
decks with PNG and SVG figures, the comparison report, the check pages) in chromium, driven
over the DevTools protocol (cdp.py):
  - every <img> has decoded (complete and naturalWidth > 0);
  - nothing was logged to the console as an error, no exception was thrown, no request
    failed;
  - a screenshot of the page is not blank (many distinct colours, enough dark pixels);
  - print-to-PDF of the slides gives exactly one page per slide, each 16:9 (pdfinfo);
  - with --figures svg the printed slides hold no raster image (the figures stay vector),
    with PNG figures one image per figure at least (pdfimages).
  - at 1920x1080, for the Jaguar's, the course car's and an SI car's slides, no slide's
    content reaches past its footer or edges, every chart is drawn at least 70% as
    wide as the slide, and a short table alone on its slide is set for the room (14 pt or
    more, or 30% of the slide's height) (one screenshot per Jaguar slide in WORK_DIR/slides-shots/;
    FLATRIDE_SLIDE_SHOTS=all shoots every deck);
  - every deck is a deck (deck_checks.py): fits the window at 1280x720 and 800x450, moves
    by the keyboard, numbers its slides, sets its text in the deck's type scale, and names
    no command-line option or library.
Screenshots and the PDF stay in WORK_DIR for people to look at.
Exit 77 (ctest SKIP_RETURN_CODE) when chromium or pdfinfo is absent.
"""
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

from cdp import Browser, find_chromium, problems_in, skip
import deck_checks
import report_documents


def png_pixels(data):
    """Decode an 8-bit RGB/RGBA PNG (what chromium writes) into (width, height, rows)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width, height, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "unexpected PNG format"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def check_screenshot(png, name):
    width, height, bpp, rows = png_pixels(png)
    colours, dark, total = set(), 0, 0
    for y in range(0, height, 3):
        row = rows[y]
        for x in range(0, width, 3):
            px = row[x * bpp:x * bpp + 3]
            colours.add(px)
            total += 1
            if px[0] + px[1] + px[2] < 300:
                dark += 1
    ok = len(colours) > 50 and dark > total * 0.005
    print("%s: %dx%d, %d distinct colours, %.1f%% dark pixels" %
          (name, width, height, len(colours), 100.0 * dark / total))
    return ok


def print_width_problems(browser):
    """Tables wider than an A4 page's text (180 mm, 680 CSS px) in print: paper does not
    scroll, so their last columns would be cut off."""
    browser.send("Emulation.setEmulatedMedia", {"media": "print"})
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": 680, "height": 960, "deviceScaleFactor": 1, "mobile": False})
    wide = browser.evaluate(
        "Array.from(document.querySelectorAll('main table')).filter(t =>"
        " t.getBoundingClientRect().right > document.querySelector('main')"
        ".getBoundingClientRect().right + 1).map(t => (t.closest('figure') || t)"
        ".querySelector('figcaption') ? t.closest('figure').querySelector('figcaption')"
        ".textContent.trim().slice(0, 40) : 'a table')")
    browser.send("Emulation.setEmulatedMedia", {"media": ""})
    browser.send("Emulation.clearDeviceMetricsOverride")
    return ["printed, %s is wider than the page" % w for w in wide]


def pdf_pages(pdf_path):
    out = subprocess.run(["pdfinfo", pdf_path], capture_output=True, text=True, check=True).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", out, re.M).group(1))
    size = re.search(r"^Page size:\s+([\d.]+) x ([\d.]+) pts", out, re.M)
    return pages, float(size.group(1)), float(size.group(2))


def pdf_images(pdf_path):
    """Number of raster images in a PDF (pdfimages -list: two header lines, one per image)."""
    out = subprocess.run(["pdfimages", "-list", pdf_path], capture_output=True, text=True,
                         check=True).stdout
    return max(0, len(out.splitlines()) - 2)
# Every slide: nothing of the head or body reaches past the footer or the slide's edges, and
# every chart is drawn at least 70% as wide as the slide (object-fit: contain draws the
# picture at the smaller of the box's width and its height times the aspect ratio).
SLIDE_LAYOUT_JS = r"""
Array.from(document.querySelectorAll('section.slide:not(.title-slide)')).flatMap(s => {
  const r = s.getBoundingClientRect();
  const foot = s.querySelector('.slide-foot');
  const limit = foot ? foot.getBoundingClientRect().top : r.bottom;
  const out = [];
  s.querySelectorAll('.slide-head *, .slide-body *').forEach(e => {
    const b = e.getBoundingClientRect();
    if (b.width === 0 && b.height === 0) return;
    if (getComputedStyle(e).display === 'none') return;
    if (b.bottom > limit + 1 || b.right > r.right + 1 || b.left < r.left - 1)
      out.push(s.id + ': ' + e.tagName.toLowerCase() + (e.className ? '.' + e.className : '') +
               ' leaves its page (bottom ' + Math.round(b.bottom - limit) + ' px past the footer)');
  });
  s.querySelectorAll('.slide-main img').forEach(i => {
    const b = i.getBoundingClientRect();
    const drawn = Math.min(b.width, b.height * i.naturalWidth / i.naturalHeight);
    if (drawn < 0.7 * r.width)
      out.push(s.id + ': chart drawn ' + Math.round(100 * drawn / r.width) +
               '% of the slide width (needs >= 70%)');
  });
  // a short table alone on its slide is set for the room: type of 14 pt or more, or a table
  // at least 30% of the slide's height (the 13 pt default left two thirds empty)
  const tab = s.querySelector('.slide-main figure.table table');
  if (tab && !s.querySelector('.slide-main img') && !s.querySelector('.bullets li') &&
      !s.querySelector('.worked')) {
    const rows = tab.querySelectorAll('tbody tr').length;
    const cols = tab.querySelectorAll('thead th').length;
    const cell = tab.querySelector('tbody td');
    const pt = cell ? parseFloat(getComputedStyle(cell).fontSize) * 0.75 : 0;
    const share = tab.getBoundingClientRect().height / r.height;
    if (rows <= 8 && cols <= 6 && pt < 14 && share < 0.3)
      out.push(s.id + ': a ' + rows + '-row table alone on its slide is set in ' + pt.toFixed(1) +
               ' pt and fills ' + Math.round(100 * share) + '% of the height');
  }
  return out.slice(0, 3);
})
"""


def slide_layout_problems(browser):
    return browser.evaluate(SLIDE_LAYOUT_JS)


def save_slide_shots(browser, out_dir):
    """One 1920x1080 screenshot per slide, for people to look at (each shown in turn)."""
    os.makedirs(out_dir, exist_ok=True)
    rects = browser.evaluate(
        "Array.from(document.querySelectorAll('section.slide')).map(s => {"
        " const r = s.getBoundingClientRect();"
        " return [s.id, r.left + window.scrollX, r.top + window.scrollY, r.width, r.height]; })")
    for sid, x, y, w, h in rects:
        browser.evaluate("location.hash = '#%s'; new Promise(r => requestAnimationFrame(() =>"
                         " requestAnimationFrame(r)))" % sid)
        shot = browser.send("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": x, "y": y, "width": w, "height": h, "scale": 1920.0 / w}})
        with open(os.path.join(out_dir, sid + ".png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    docs, work = report_documents.load(sys.argv[1]), os.path.abspath(sys.argv[2])
    exe = find_chromium()
    if not exe:
        skip("chromium not found (apt-get install chromium): real-browser test not run")
    if not shutil.which("pdfinfo"):
        skip("pdfinfo not found (apt-get install poppler-utils): real-browser test not run")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    html = {d["name"]: d["html"] for d in docs}
    with open(os.path.join(os.path.dirname(html["report"]), "manifest.json")) as f:
        manifest = json.load(f)
    n_figures = sum(1 for e in manifest["files"] if e["path"].startswith("figures/"))
    failures = []
    profile = tempfile.mkdtemp(prefix="flatride-chromium-")
    browser = Browser(exe, profile)
    try:
        for name, index in html.items():
            browser.open("file://" + index)
            if name.startswith("slides"):
                browser.send("Emulation.setDeviceMetricsOverride",
                             {"width": 1920, "height": 1080, "deviceScaleFactor": 1,
                              "mobile": False})
            images = browser.evaluate(
                "Array.from(document.images).map(i => [i.getAttribute('src').slice(0, 48),"
                " i.complete, i.naturalWidth, i.naturalHeight])")
            bad = [i for i in images if not i[1] or i[2] <= 0]
            print("%s: %d images, %d not decoded" % (name, len(images), len(bad)))
            if name in ("report", "single", "slides") and len(images) != n_figures:
                failures.append("%s: %d images on the page, the report has %d figures" %
                                (name, len(images), n_figures))
            for b in bad:
                failures.append("%s: image %s did not decode" % (name, b[0]))
            maths = browser.evaluate("document.getElementsByTagName('math').length")
            print("%s: %d MathML equations" % (name, maths))
            for p in problems_in(browser.events):
                failures.append("%s: %s" % (name, p))
            shot = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"})["data"])
            shot_path = os.path.join(work, name + "-screenshot.png")
            with open(shot_path, "wb") as f:
                f.write(shot)
            if not check_screenshot(shot, shot_path):
                failures.append("%s: the screenshot looks blank" % name)
            if name == "report":
                full = browser.send("Page.captureScreenshot",
                                    {"format": "png", "captureBeyondViewport": True})
                with open(os.path.join(work, "report-full.png"), "wb") as f:
                    f.write(base64.b64decode(full["data"]))
                failures += ["report: %s" % p for p in print_width_problems(browser)]
            if name.startswith("slides"):
                failures += ["%s: %s" % (name, p) for p in slide_layout_problems(browser)]
                if name == "slides" or os.environ.get("FLATRIDE_SLIDE_SHOTS") == "all":
                    save_slide_shots(browser, os.path.join(work, name + "-shots"))
            if name in ("slides", "slides-svg"):
                n_slides = browser.evaluate("document.querySelectorAll('section.slide').length")
                pdf = browser.send("Page.printToPDF", {"preferCSSPageSize": True,
                                                       "printBackground": True}, timeout_s=120)
                pdf_path = os.path.join(work, name + ".pdf")
                with open(pdf_path, "wb") as f:
                    f.write(base64.b64decode(pdf["data"]))
                pages, w_pt, h_pt = pdf_pages(pdf_path)
                print("%s: %d slides, PDF %d pages of %.0f x %.0f pt" % (name, n_slides, pages, w_pt, h_pt))
                # PNG figures print as images; SVG figures stay vector (no image at all)
                n_images = pdf_images(pdf_path)
                print("%s: %d raster images in the PDF" % (name, n_images))
                if name == "slides-svg" and n_images != 0:
                    failures.append("slides-svg: %d raster images in the printed PDF, expected "
                                    "none (SVG figures)" % n_images)
                if name == "slides" and n_images < n_figures:
                    failures.append("slides: %d raster images in the printed PDF for %d PNG "
                                    "figures" % (n_images, n_figures))
                if pages != n_slides:
                    failures.append("slides: %d slides printed to %d PDF pages" % (n_slides, pages))
                if abs(w_pt / h_pt - 16.0 / 9.0) > 0.01:
                    failures.append("slides: PDF page %.0f x %.0f pt is not 16:9" % (w_pt, h_pt))
                overflow = browser.evaluate(
                    "Array.from(document.querySelectorAll('section.slide')).filter(s =>"
                    " s.scrollHeight > s.clientHeight + 2).map(s => s.id)")
                if overflow:
                    failures.append("slides: content overflows on %s" % ", ".join(overflow))
            if name.startswith("slides"):
                users_deck = name == "slides-si"  # the course car's and the Jaguar's cite the course
                failures += ["%s: %s" % (name, p)
                             for p in deck_checks.deck_problems(browser, users_deck)]
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print("browser test: %s" % ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
