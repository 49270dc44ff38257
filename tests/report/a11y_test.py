#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every HTML document flatride writes has no accessibility violation axe-core finds.

usage: a11y_test.py DOCUMENTS_DIR AXE_JS

Opens each document report_documents.py wrote into DOCUMENTS_DIR (the ctest fixture) in
chromium (cdp.py), injects axe-core (the file AXE_JS, from the build tree) and runs all its
default rules, WCAG A/AA and best practices: any violation of any impact fails, and there is
no allow-list. Slides are checked at 1920x1080; the other documents at 1280x900 and (but the
self-contained report, the same markup as the report's) at a phone's 390x844, where more
tables and equations scroll sideways and where the page itself must not (reflow). Then the
order a screen reader announces a figure in: its caption first, then the picture, then its
value list; and no keyboard stop is a box of no size (Tab landing on nothing to see).
Exit 77 (skip) when chromium or axe-core is absent, except under CI (see checkers.py).
"""
import os
import shutil
import sys
import tempfile
import time

import checkers
import report_documents
from cdp import Browser, find_chromium, problems_in

DESKTOP, PHONE, SLIDES = (1280, 900), (390, 844), (1920, 1080)


def viewports(doc):
    if doc["kind"] == "slides":
        return [SLIDES]
    # the self-contained report is the report's markup with the figures inline: once is enough
    return [DESKTOP] if doc["name"] == "single" else [DESKTOP, PHONE]

AXE_RUN = """
axe.run(document, {resultTypes: ['violations']}).then(r => r.violations.map(v => ({
  id: v.id, impact: v.impact, help: v.help, count: v.nodes.length,
  nodes: v.nodes.slice(0, 3).map(n => n.target.join(' ') + ': ' +
                                 (n.failureSummary || '').replace(/\\s+/g, ' ').slice(0, 240))
})))
"""

# A figure's children in document order, reduced to caption / image / values (a value list, a
# table of values, or the box that scrolls one).
FIGURE_ORDER_JS = """
(() => {
  const kind = c => c.tagName === 'FIGCAPTION' ? 'caption' : c.tagName === 'IMG' ? 'image' :
    c.matches('dl.keys, table.values') || (c.matches('.scroll') && c.querySelector('table.values'))
      ? 'values' : c.tagName.toLowerCase();
  return Array.from(document.querySelectorAll('figure.figure')).map(f =>
    [f.id, Array.from(f.children).map(kind).join(',')]);
})()
"""


# Keyboard stops (links, boxes with tabindex) that are rendered but have no size: Tab would
# land on something nobody can see.
HIDDEN_STOPS_JS = """
Array.from(document.querySelectorAll('a[href], [tabindex]')).filter(e => {
  if (e.tabIndex < 0 || e.getClientRects().length === 0) return false;  // not a stop
  const r = e.getBoundingClientRect();
  return r.width < 1 || r.height < 1;
}).map(e => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') +
             (e.closest('[id]') ? ' in #' + e.closest('[id]').id : ''))
"""


def hidden_stop_problems(browser):
    stops = browser.evaluate(HIDDEN_STOPS_JS)
    if not stops:
        return []
    return ["%d keyboard stops have no size: %s" % (len(stops), "; ".join(stops[:3]))]


def figure_order_problems(browser):
    figures = browser.evaluate(FIGURE_ORDER_JS)
    bad = [(fid, order) for fid, order in figures
           if order.split(",")[:2] != ["caption", "image"] or
           any(p != "values" for p in order.split(",")[2:])]
    if not bad:
        return []
    return ["%d of %d figures are not read caption, image, then values: %s" % (
        len(bad), len(figures), "; ".join("%s reads %s" % b for b in bad[:3]))]


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    docs = report_documents.load(sys.argv[1])
    exe = checkers.require(find_chromium(), "chromium", "apt-get install chromium")
    axe_path = checkers.require(sys.argv[2], "axe-core (axe.min.js)",
                                "the npm package axe-core, installed by cmake with npm")
    with open(axe_path, encoding="utf-8") as f:
        axe = f.read()
    failures = []
    profile = tempfile.mkdtemp(prefix="flatride-chromium-")
    browser = Browser(exe, profile)
    try:
        for d in docs:
            browser.open("file://" + d["html"])
            for w, h in viewports(d):
                browser.send("Emulation.setDeviceMetricsOverride",
                             {"width": w, "height": h, "deviceScaleFactor": 1, "mobile": False})
                browser.evaluate("new Promise(r => requestAnimationFrame(() => "
                                 "requestAnimationFrame(r)))")
                if d["kind"] == "slides":  # every slide at once: the deck's page without its script
                    browser.evaluate("document.documentElement.classList.remove('deck-on'); true")
                t0 = time.time()
                browser.evaluate(axe + "\n;true")
                found = browser.evaluate(AXE_RUN)
                print("%s at %dx%d: %d axe-core violations (%.1f s)" %
                      (d["name"], w, h, len(found), time.time() - t0))
                # Reflow (WCAG 1.4.10): a wide table or picture scrolls in its own box or
                # shrinks, the page itself never sideways (the slides keep their 16:9 size).
                page_w = browser.evaluate("document.documentElement.scrollWidth")
                if d["kind"] != "slides" and page_w > w + 1:
                    failures.append("%s at %dx%d: the page is %d px wide, it scrolls sideways"
                                    % (d["name"], w, h, page_w))
                for v in found:
                    failures.append("%s at %dx%d: %s (%s, %d nodes): %s\n      %s" % (
                        d["name"], w, h, v["id"], v["impact"], v["count"], v["help"],
                        "\n      ".join(v["nodes"])))
            failures += ["%s: %s" % (d["name"], p) for p in figure_order_problems(browser)]
            failures += ["%s: %s" % (d["name"], p) for p in hidden_stop_problems(browser)]
            failures += ["%s: %s" % (d["name"], p) for p in problems_in(browser.events)]
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print("accessibility test: %d documents, %s" % (len(docs), "FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
