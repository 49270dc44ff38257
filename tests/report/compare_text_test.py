#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The comparison report's visible text reads as words, not as the program's keys.

usage: compare_text_test.py FLATRIDE_BINARY WORK_DIR BASE CANDIDATE [BASE CANDIDATE ...]

Writes `flatride report -v BASE -v CANDIDATE` for each pair and reads the page's visible text
(what a reader sees: no markup, attributes, style or script):
  - no raw key: no snake_case id (iso_1_comfort, static_deflection_m, study.speed);
  - no value repeated beside itself ("3.23 m (3.23 m)"), no row name saying a phrase twice
    ("Mass ratio mus/ms, mus/ms = 0.1");
  - no two rows of one table named alike (seven rows "bump through the spring only"), and
    in the verdicts, only verdicts (pass/fail, a comfort band, a mode's kind);
  - no per cent of a value that crosses zero (a "%" change where base and candidate differ
    in sign);
  - the page says at which study conditions the cars are compared;
  - `report` prints one "Output created" line and nothing else on stderr.
"""
import html.parser
import os
import re
import subprocess
import sys

RAW_KEY = re.compile(r"\b[a-z][a-z0-9]*(?:_[a-z0-9]+)+\b|\b(?:study|body|front|rear|geometry|"
                     r"quarter|vehicle)\.[a-z_]+\b")
REPEAT = re.compile(r"(-?\d[\d.,]*\s*[^\s()]*)\s*\(\1\)")
VERDICT = re.compile(r"^(pass|fail|not evaluated|pitch|bounce|[a-z ]*uncomfortable[a-z /]*)$")


class Visible(html.parser.HTMLParser):
    """Visible text, and the tables as lists of rows of cell texts."""

    def __init__(self):
        super().__init__()
        self.text, self.skip = [], 0
        self.tables, self.row, self.cell = [], None, None
        self.section = None

    def handle_starttag(self, tag, attrs):
        if tag in ("style", "script", "head"):
            self.skip += 1
        a = dict(attrs)
        if tag == "section":
            self.section = a.get("id")
        if tag == "table":
            self.tables.append({"section": self.section, "rows": []})
        elif tag == "tr":
            self.row = []
        elif tag in ("td", "th") and self.row is not None:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag in ("style", "script", "head"):
            self.skip -= 1
        elif tag in ("td", "th") and self.cell is not None:
            self.row.append(self.cell.strip())
            self.cell = None
        elif tag == "tr" and self.row is not None:
            if self.tables:
                self.tables[-1]["rows"].append(self.row)
            self.row = None

    def handle_data(self, data):
        if self.skip:
            return
        self.text.append(data)
        if self.cell is not None:
            self.cell += data


def number(text):
    m = re.match(r"^\s*([-+\u2212]?\d[\d.]*(?:e[-+]?\d+)?)", text)
    return float(m.group(1).replace("\u2212", "-")) if m else None


def check_pair(exe, work, base, cand):
    name = "-".join(os.path.splitext(os.path.basename(x))[0] for x in (base, cand))
    out = os.path.join(work, name)
    r = subprocess.run([exe, "report", "-v", base, "-v", cand, "-o", out],
                       capture_output=True, text=True, check=True)
    failures = []
    lines = r.stderr.splitlines()
    if lines != ["Output created: %s/index.html" % out]:
        failures.append("%s: stderr is %r, not the one Output created line" % (name, lines[:4]))
    page = Visible()
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        page.feed(f.read())
    # file names are the user's, not keys of the program
    text = re.sub(r"\S*/\S+|\S+\.ini\b", "FILE", "\n".join(page.text))
    for m in sorted(set(RAW_KEY.findall(text)))[:10]:
        failures.append("%s: raw key %r in the visible text" % (name, m))
    for m in sorted(set(REPEAT.findall(text)))[:10]:
        failures.append("%s: %r repeated beside itself" % (name, m))
    if not re.search(r"study conditions", text, re.I):
        failures.append("%s: the page does not say at which study conditions" % name)
    n_rows = 0
    for t in page.tables:
        rows = t["rows"][1:]  # the header row aside
        n_rows += len(rows)
        names = [" | ".join(r[:2]) if t["section"] == "changed" else r[0] for r in rows if r]
        for n in names:
            said_twice = re.search(r"(\S[^,]{5,}), \1", n)
            if said_twice:
                failures.append("%s: row %r says %r twice" % (name, n, said_twice.group(1)))
        for dup in sorted({n for n in names if names.count(n) > 1})[:5]:
            failures.append("%s: %d rows named %r in one table" % (name, names.count(dup), dup))
        if t["section"] == "verdicts":
            for r in rows:
                for v in r[1:]:
                    if v != "-" and not VERDICT.match(v):
                        failures.append("%s: verdict row %r holds %r, not a verdict" %
                                        (name, r[0], v))
        head = t["rows"][0] if t["rows"] else []
        if "Change %" in head:
            bi, ci, pi = 2, 3, head.index("Change %")
            for r in rows:
                b, c = number(r[bi]), number(r[ci])
                if b is not None and c is not None and b * c <= 0 and "%" in r[pi]:
                    failures.append("%s: %r: %s of a value going from %s to %s" %
                                    (name, r[0], r[pi], r[bi], r[ci]))
    print("%s: %d characters, %d table rows read, %d problems" %
          (name, len(text), n_rows, len(failures)))
    if n_rows < 100:
        failures.append("%s: only %d table rows on the page" % (name, n_rows))
    return failures


def main():
    if len(sys.argv) < 5 or len(sys.argv) % 2 == 0:
        print(__doc__)
        return 2
    exe, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    os.makedirs(work, exist_ok=True)
    failures = []
    pairs = sys.argv[3:]
    for i in range(0, len(pairs), 2):
        failures += check_pair(exe, work, pairs[i], pairs[i + 1])
    for f in failures[:60]:
        print("FAIL: " + f)
    print("comparison text test: %s" % ("FAILED" if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
