#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The comparison report in a real browser (Debian's chromium, headless, no network).

usage: compare_browser_test.py FLATRIDE_BINARY WORK_DIR BASE CANDIDATE [BASE CANDIDATE ...]

Writes `flatride report -v BASE -v CANDIDATE` for each pair into WORK_DIR and opens it:
  - at 1280 and at 800 CSS px wide the page does not scroll sideways, no table's box needs
    scrolling sideways, and every figure lies within the text column (no <img> wider than
    main's content box);
  - printed (print media, A4 text width of 180 mm = 680 CSS px) no figure and no table is
    wider than the page, and print-to-PDF gives A4 pages (pdfinfo) whose count is at least one per figure
    pair of pages (the figures are on paper, not cut);
  - one screenshot per viewport height of the page at 1280 px in WORK_DIR/<pair>-shots/ for
    people to read page by page.
Exit 77 (ctest SKIP_RETURN_CODE) when chromium or pdfinfo is absent.
"""
import base64
import os
import re
import shutil
import subprocess
import sys
import tempfile

from cdp import Browser, find_chromium, problems_in, skip

# Sideways overflow of the page, and figures past the right edge of main's content box.
FIT_JS = r"""
(() => {
  const out = [];
  const doc = document.documentElement;
  if (doc.scrollWidth > doc.clientWidth + 1)
    out.push('the page scrolls sideways: ' + doc.scrollWidth + ' px wide in ' +
             doc.clientWidth + ' px');
  const main = document.querySelector('main');
  const cs = getComputedStyle(main);
  const m = main.getBoundingClientRect();
  const right = m.right - parseFloat(cs.paddingRight) + 1;
  const left = m.left + parseFloat(cs.paddingLeft) - 1;
  // a table that needs its box scrolled sideways hides its last columns
  document.querySelectorAll('main .scroll').forEach(s => {
    if (s.scrollWidth > s.clientWidth + 1) {
      const cap = s.closest('section').querySelector('h2');
      out.push('a table of "' + (cap ? cap.textContent.trim() : '?') + '" scrolls sideways: ' +
               s.scrollWidth + ' px in ' + s.clientWidth + ' px');
    }
  });
  document.querySelectorAll('main img').forEach(i => {
    const b = i.getBoundingClientRect();
    if (b.right > right || b.left < left)
      out.push('figure ' + i.getAttribute('src') + ' is ' + Math.round(b.width) +
               ' px wide, past the column (' + Math.round(right - left) + ' px)');
  });
  return out;
})()
"""


def pdf_info(path):
    out = subprocess.run(["pdfinfo", path], capture_output=True, text=True, check=True).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", out, re.M).group(1))
    size = re.search(r"^Page size:\s+([\d.]+) x ([\d.]+) pts", out, re.M)
    return pages, float(size.group(1)), float(size.group(2))


def save_shots(browser, out_dir, width, height):
    """The page at width x height, one PNG per screenful, top to bottom."""
    os.makedirs(out_dir, exist_ok=True)
    total = browser.evaluate("document.documentElement.scrollHeight")
    y, n = 0, 0
    while y < total and n < 80:
        browser.evaluate("window.scrollTo(0, %d)" % y)
        shot = browser.send("Page.captureScreenshot", {"format": "png"})
        with open(os.path.join(out_dir, "page-%02d.png" % (n + 1)), "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        y += height
        n += 1


def check_pair(browser, exe, work, base, cand):
    name = "-".join(os.path.splitext(os.path.basename(x))[0] for x in (base, cand))
    out = os.path.join(work, name)
    subprocess.run([exe, "report", "-q", "-v", base, "-v", cand, "-o", out], check=True,
                   env=dict(os.environ, SOURCE_DATE_EPOCH="1765670400"))
    failures = []
    browser.open("file://" + os.path.join(out, "index.html"))
    for p in problems_in(browser.events):
        failures.append("%s: %s" % (name, p))
    n_images = browser.evaluate("document.querySelectorAll('main img').length")
    if n_images == 0:
        failures.append("%s: no figures on the page" % name)
    for width in (1280, 800):
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": width, "height": 900, "deviceScaleFactor": 1, "mobile": False})
        problems = browser.evaluate(FIT_JS)
        print("%s at %d px: %d figures, %d problems" % (name, width, n_images, len(problems)))
        failures += ["%s at %d px: %s" % (name, width, p) for p in problems[:5]]
        if width == 1280 and os.environ.get("FLATRIDE_COMPARE_SHOTS"):
            save_shots(browser, os.path.join(work, name + "-shots"), width, 900)
    # paper: A4 text width (180 mm = 680 CSS px)
    browser.send("Emulation.setEmulatedMedia", {"media": "print"})
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": 680, "height": 960, "deviceScaleFactor": 1, "mobile": False})
    wide = browser.evaluate(
        "Array.from(document.querySelectorAll('main img')).filter(i =>"
        " i.getBoundingClientRect().right > 681).map(i => i.getAttribute('src') + ' ' +"
        " Math.round(i.getBoundingClientRect().width) + ' px')")
    failures += ["%s printed: figure %s wider than the page" % (name, w) for w in wide[:5]]
    # paper does not scroll: a table wider than the page loses its last columns
    wide = browser.evaluate(
        "Array.from(document.querySelectorAll('main table')).filter(t =>"
        " t.getBoundingClientRect().right > 681).map(t => t.closest('section').id + ' ' +"
        " Math.round(t.getBoundingClientRect().width) + ' px')")
    failures += ["%s printed: a table of %s wider than the page" % (name, w) for w in wide[:5]]
    browser.send("Emulation.setEmulatedMedia", {"media": ""})
    browser.send("Emulation.clearDeviceMetricsOverride")
    pdf = browser.send("Page.printToPDF", {"preferCSSPageSize": True, "printBackground": True},
                       timeout_s=180)
    pdf_path = os.path.join(work, name + ".pdf")
    with open(pdf_path, "wb") as f:
        f.write(base64.b64decode(pdf["data"]))
    pages, w_pt, h_pt = pdf_info(pdf_path)
    print("%s: PDF %d pages of %.0f x %.0f pt" % (name, pages, w_pt, h_pt))
    if abs(w_pt - 595) > 2 or abs(h_pt - 842) > 2:
        failures.append("%s: PDF page %.0f x %.0f pt is not A4" % (name, w_pt, h_pt))
    if pages < n_images // 2:
        failures.append("%s: %d figures printed on %d pages" % (name, n_images, pages))
    return failures


def main():
    if len(sys.argv) < 5 or len(sys.argv) % 2 == 0:
        print(__doc__)
        return 2
    exe, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    chromium = find_chromium()
    if not chromium:
        skip("chromium not found (apt-get install chromium): comparison browser test not run")
    if not shutil.which("pdfinfo"):
        skip("pdfinfo not found (apt-get install poppler-utils): comparison browser test not run")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    profile = tempfile.mkdtemp(prefix="flatride-chromium-")
    browser = Browser(chromium, profile)
    failures = []
    try:
        pairs = sys.argv[3:]
        for i in range(0, len(pairs), 2):
            failures += check_pair(browser, exe, work, pairs[i], pairs[i + 1])
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print("comparison browser test: %s" % ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
