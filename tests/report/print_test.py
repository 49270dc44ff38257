#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A one-car report printed (chromium's print to PDF, A4 as its print stylesheet asks) is read
back page by page (pdftotext):
  - every table's caption is on the page where its first row is (a caption is not left at
    the foot of a page with its table on the next);
  - the last row of a table is not alone on its page (a table of two rows or more);
  - no "Data (CSV)" link is printed (a link does nothing on paper).

usage: print_test.py FLATRIDE_BINARY WORK_DIR VEHICLE...
Exit 77 (ctest SKIP_RETURN_CODE) when chromium or pdftotext is absent.
"""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile

from cdp import Browser, find_chromium, skip

# caption label, then the text of the first and the last two rows (cells joined)
TABLES_JS = """
JSON.stringify([...document.querySelectorAll('figure.table')].map(f => {
  const rows = [...f.querySelectorAll('tbody tr')].map(
      r => [...r.cells].map(c => c.textContent).join(''));
  return {label: f.querySelector('figcaption .label').textContent, rows: rows};
}))
"""


def squeeze(text):
    return "".join(text.split())


def pages_of(pdf):
    out = subprocess.run(["pdftotext", "-enc", "UTF-8", pdf, "-"], capture_output=True,
                         check=True).stdout.decode("utf-8")
    return [squeeze(p) for p in out.split("\f")]


def find(pages, needle, start=(0, 0)):
    """(page, offset) of the first needle at or after start, or None."""
    p0, off = start
    for p in range(p0, len(pages)):
        i = pages[p].find(needle, off if p == p0 else 0)
        if i >= 0:
            return p, i
    return None


def check(pdf, tables, name):
    pages = pages_of(pdf)
    failures = []
    if any("Data(CSV)" in p for p in pages):
        failures.append("%s: the printed report shows a 'Data (CSV)' link" % name)
    for t in tables:
        label = squeeze(t["label"])
        at = find(pages, label)
        rows = [squeeze(r) for r in t["rows"] if squeeze(r)]
        if not at or not rows:
            continue
        first = find(pages, rows[0], at)
        if first and first[0] != at[0]:
            failures.append("%s: the caption of %s is on page %d, its first row on page %d" %
                            (name, t["label"], at[0] + 1, first[0] + 1))
        if len(rows) >= 2 and first:
            before = find(pages, rows[-2], first)
            last = find(pages, rows[-1], before) if before else None
            if before and last and last[0] != before[0]:
                failures.append("%s: the last row of %s is alone on page %d" %
                                (name, t["label"], last[0] + 1))
    return failures, len(pages)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    exe, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    chromium = find_chromium()
    if not chromium or not shutil.which("pdftotext"):
        skip("chromium or pdftotext not found")
    os.makedirs(work, exist_ok=True)
    failures = []
    profile = tempfile.mkdtemp(prefix="flatride-print-")
    browser = Browser(chromium, profile)
    try:
        for vehicle in sys.argv[3:]:
            name = os.path.splitext(os.path.basename(vehicle))[0]
            out = os.path.join(work, name)
            subprocess.run([exe, "report", "-q", "-v", vehicle, "-o", out], check=True,
                           env=dict(os.environ, SOURCE_DATE_EPOCH="1765670400"))
            browser.open("file://" + os.path.join(out, "index.html"))
            tables = json.loads(browser.evaluate(TABLES_JS))
            pdf = browser.send("Page.printToPDF", {"preferCSSPageSize": True}, timeout_s=180)
            path = os.path.join(work, name + ".pdf")
            with open(path, "wb") as f:
                f.write(base64.b64decode(pdf["data"]))
            f, n = check(path, tables, name)
            print("%s: %d pages, %d tables, %d problems" % (name, n, len(tables), len(f)))
            failures += f
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
