#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The text a reader of a one-car report sees, checked for what an editor would strike.

usage: visible_text.py FLATRIDE_BINARY WORK_DIR VEHICLE...

For each vehicle (a file or a built-in) it builds the report in both profiles (`--profile course` and the
review, a file's default) and reads the visible text of index.html (no markup, attributes,
style or script; text inside <code> is a key or file name shown as such and is left alone):
  - no raw key: no snake_case word ("laden_sprung_mass", "iso_1_comfort");
  - no value said twice: "3.23 m (3.23 m)", "20 mph (20 mph)";
  - a review names no internal id (a catalogue name in quotes, "seed 003", "slide 20"), and
    its footnotes quote no number this car's report does not show elsewhere (an erratum of
    the course's car);
  - no table has a column or a row with nothing in it (the half car's columns of a car
    without pitch data).
python3 standard library only.
"""
import html.parser
import os
import re
import subprocess
import sys

BLOCK = {"p", "li", "tr", "div", "h1", "h2", "h3", "figcaption", "dt", "dd", "td", "th",
         "br", "caption", "ul", "ol", "table", "section", "figure", "nav", "header", "footer"}
HIDDEN = {"style", "script", "title", "head"}


class Visible(html.parser.HTMLParser):
    """Visible text in blocks; footnotes apart; the cells of every table."""

    def __init__(self):
        super().__init__()
        self.hidden = self.code = 0
        self.parts, self.footnotes, self.tables = [], [], []
        self.stack = []
        self.foot = self.std = None
        # where a standard's own unit is stated beside the document's, and the errata
        # appendix, which quotes each source in its units
        self.standard = []
        self.table = self.row = self.cell = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        cls = (a.get("class") or "").split()
        if tag in HIDDEN:
            self.hidden += 1
        if tag == "code" or (tag == "p" and "subtitle" in cls):
            self.code += 1  # a key, a file name or the file's notes: the user's own words
            self.stack.append(tag)
        if tag in BLOCK:
            self.parts.append("\n")
        if tag == "p" and "footnote" in cls:
            self.foot = []
        if tag == "p" and "standard-unit" in cls:
            self.std = len(self.parts)
        if tag == "table":
            self.table = []
            if "errata" in cls:
                self.std = len(self.parts)  # the course's errata, each in its source's unit
        elif tag == "tr" and self.table is not None:
            self.row = []
        elif tag in ("td", "th") and self.row is not None:
            self.cell = []

    def handle_endtag(self, tag):
        if tag in HIDDEN:
            self.hidden -= 1
        if self.stack and self.stack[-1] == tag:
            self.stack.pop()
            self.code -= 1
        if tag in BLOCK:
            self.parts.append("\n")
        if tag == "p" and self.foot is not None:
            self.footnotes.append("".join(self.foot))
            self.foot = None
        if tag == "p" and self.std is not None:
            self.standard.append((self.std, len(self.parts)))
            self.std = None
        if tag in ("td", "th") and self.cell is not None:
            self.row.append("".join(self.cell).strip())
            self.cell = None
        elif tag == "tr" and self.row is not None:
            self.table.append(self.row)
            self.row = None
        elif tag == "table" and self.table is not None:
            self.tables.append(self.table)
            self.table = None
            if self.std is not None:
                self.standard.append((self.std, len(self.parts)))
                self.std = None

    def handle_data(self, data):
        if self.hidden:
            return
        if self.cell is not None:
            self.cell.append(data)
        if self.code:
            self.parts.append(" ")
            return
        self.parts.append(data)
        if self.foot is not None:
            self.foot.append(data)

    def text(self, without_standard=False):
        parts = list(self.parts)
        if without_standard:
            for a, b in self.standard:
                parts[a:b] = [""] * (b - a)
        return re.sub(r"[ \t]*\n[\s]*", "\n", "".join(parts))


RAW_KEY = re.compile(r"(?<![\w/-])[a-z][a-z0-9]*(?:_[a-z0-9]+)+(?![\w/-])")
# a number, optionally with a unit, then the same again in brackets
NUMBER_UNIT = r"[-\u2212]?\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?(?: ?[^\s()\d,;:]+)?"
REPEAT = re.compile(r"(?<![\w.])(%s) \((\1)\)" % NUMBER_UNIT)
INTERNAL = [
    (re.compile(r"'[a-z0-9]+(?:-[a-z0-9]+)+'"), "an item id"),
    (re.compile(r"\bseed 0\d\d\b"), "a course source's number"),
    (re.compile(r"\bslides? \d+\b"), "a course slide"),
    (re.compile(r"\bcourse:"), "a row named by the course"),
    (re.compile(r"the course's k[fr]\b"), "the course's symbols"),
]
NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def check_page(path, review, own):
    with open(path, encoding="utf-8") as f:
        page = Visible()
        page.feed(f.read())
    text = page.text()
    for word in own:  # the file's own name and path: the user's words
        text = text.replace(word, " ")
    failures = []

    def fail(what, m):
        line = text[max(0, m.start() - 50):m.end() + 30].replace("\n", " | ")
        failures.append("%s: %s %r in \"...%s...\"" % (path, what, m.group(0), line))

    for m in RAW_KEY.finditer(text):
        fail("raw key", m)
    for m in REPEAT.finditer(text):
        fail("value said twice", m)
    if review:
        for rx, what in INTERNAL:
            for m in rx.finditer(text):
                fail(what, m)
        rest = text
        for note in page.footnotes:
            rest = rest.replace(note, " ")
        shown = set(NUMBER.findall(rest))
        for note in page.footnotes:
            for m in NUMBER.finditer(note):
                x = m.group(0)
                small = re.fullmatch(r"\d", x) is not None  # "2 sqrt(k m)", "sqrt(2)"
                if not small and x not in shown:
                    failures.append("%s: footnote quotes %s, a number this report does not "
                                    "show: %r" % (path, x, note))
    for t in page.tables:
        if len(t) < 2:
            continue
        head, body = t[0], t[1:]
        for c in range(1, len(head)):
            if all(c >= len(r) or not r[c] or r[c] == "\u2014" for r in body):
                failures.append("%s: table column %r is empty in every row" % (path, head[c]))
        for r in body:
            if len(r) > 1 and all(not x or x == "\u2014" for x in r[1:]):
                failures.append("%s: table row %r has nothing in it" % (path, r[0]))
    return failures


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    exe, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    failures = []
    for car in sys.argv[3:]:
        own = [car]
        if os.path.exists(car):  # a file: its path and name are the user's words
            with open(car, encoding="utf-8") as f:
                m = re.search(r"(?m)^name\s*=\s*(\S+)", f.read())
            own += [os.path.basename(car)] + ([m.group(1)] if m else [])
        for profile in ("course", "review"):
            out = os.path.join(work, "%s-%s" % (os.path.splitext(os.path.basename(car))[0],
                                                profile))
            subprocess.run([exe, "report", "-q", "-v", car, "--profile", profile, "-o", out],
                           check=True, env=dict(os.environ, SOURCE_DATE_EPOCH="1765670400"))
            f = check_page(os.path.join(out, "index.html"), profile == "review", own)
            print("%s (%s): %d problems" % (car, profile, len(f)))
            failures += f
    for f in failures[:80]:
        print("FAIL " + f)
    print("%d problems" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
