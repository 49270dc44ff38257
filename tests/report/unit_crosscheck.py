#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every number a report shows, read back from the page and checked against `flatride data`.

usage: unit_crosscheck.py FLATRIDE_BINARY WORK_DIR VEHICLE... [BASE+CANDIDATE...]

For each vehicle (a built-in name or a vehicle file) it builds the report, parses every table
and every value list in index.html, converts each shown number from the unit its column
header, row or label states into SI, and compares it with the SI number of the same item
from `flatride data ITEM --format json` (rtol 1e-3: the page shows 4 significant digits).
A table whose header names one unit while its numbers are in another (in/s^2 under
"m/s²") fails, and so does a value list that says what a number is in the wrong unit, and
so does a unit of the other system anywhere in the page's visible text (an axis unit in a
caption, an SI quote in an imperial review), except where a paragraph states a standard's
own unit beside the document's.

The page says where each number came from: a table cell carries data-ref="row,col" of the
dataset table named by its <table data-item data-table>, a value carries data-key (the
scalar's key). Numeric cells without either fail the test (every number must be checked).
An argument BASE+CANDIDATE builds the comparison report of the two instead and checks every
value of its results tables (both columns) in the unit its row states, against `flatride
data` of each vehicle in the comparison's unit system (the base's).
python3 standard library only.
"""
import html.parser
import json
import math
import os
import re
import subprocess
import sys

# Display units as the page writes them -> SI factor. "lb" is a pound of mass or of force:
# the SI unit of the data decides (kg or N).
LB_KG = 0.45359237
G = 9.80665
IN = 0.0254
FT = 0.3048
DISPLAY = {
    "": 1.0, "%": 1.0, "Hz": 1.0, "cpm": 1.0 / 60.0, "s": 1.0, "kg": 1.0, "N": 1.0,
    "mm": 1e-3, "m": 1.0, "in": IN, "ft": FT, "km/h": 1 / 3.6, "mph": 0.44704, "m/s": 1.0,
    "m/s²": 1.0, "in/s²": IN, "ft/s²": FT, "N/mm": 1e3, "N/m": 1.0, "lb/in": LB_KG * G / IN,
    "N·s/m": 1.0, "lb·s/in": LB_KG * G / IN, "kg·m²": 1.0, "lb·ft·s²": LB_KG * G * FT,
    "°": math.pi / 180, "cycle/m": 1.0, "cycle/ft": 1 / FT, "m²": 1.0, "ft²": FT * FT,
    "mm²": 1e-6, "in²": IN * IN, "s⁻²": 1.0, "m³": 1.0, "m/cycle": 1.0, "rad": 1.0,
    "1/s": 1.0, "deg": math.pi / 180, "m²/(cycle/m)": 1.0, "ft²/(cycle/ft)": FT ** 3,
    "ft/cycle": FT,
    # entries of the system matrices (M, C, K): by the kinds of row and column coordinate
    "kg·m": 1.0, "N/rad": 1.0, "N·m/rad": 1.0, "N·s/rad": 1.0, "N·m·s/rad": 1.0,
    "lb·s²": LB_KG * G, "lb/rad": LB_KG * G, "lb·ft/rad": LB_KG * G * FT,
    "lb·s/rad": LB_KG * G, "lb·ft·s/rad": LB_KG * G * FT,
}
# Data tables whose entries carry their own unit (the unit depends on row and column).
MATRICES = {"mass_matrix", "stiffness_matrix", "damping_matrix"}
# SI units of the data exports -> factor to the base SI unit.
DATA = {"": 1.0, "1": 1.0, "%": 1.0, "cpm": 1.0 / 60.0, "1/s^2": 1.0}


# A weight (a force in N the page names a weight: "Ws", "sprung weight", sprung_weight_n) is
# shown as the mass it weighs, kg or lb, in every table, list and figure of both systems.
WEIGHT_NAME = re.compile(r"weight(?!ed)|^W[a-z]{0,2}\b")
WEIGHT_UNITS = {"kg", "lb"}


def si_of_display(value, unit, data_unit):
    if unit == "lb":
        return value * (LB_KG * G if data_unit == "N" else LB_KG)
    if unit == "kg" and data_unit == "N":
        return value * G  # a weight shown as its mass
    if unit not in DISPLAY:
        raise KeyError("unknown display unit %r" % unit)
    return value * DISPLAY[unit]


def si_of_data(value, unit):
    return value * DATA.get(unit, 1.0)


NUM = re.compile(r"^\s*([-+\u2212]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def parse_number(text):
    m = NUM.match(text.replace("\u2212", "-"))
    if not m:
        return None, None
    return float(m.group(1)), m.group(2)


def header_unit(text):
    m = re.search(r"\(([^()]*)\)\s*$", text)
    return m.group(1) if m else ""


class Page(html.parser.HTMLParser):
    """Tables (with their data attributes, headers, cells) and value lists of a report."""

    def __init__(self):
        super().__init__()
        self.tables, self.values = [], []
        self.stack = []  # open elements of interest
        self.table = None
        self.cell = None
        self.dl_item = None
        self.text = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.table = {"item": a.get("data-item"), "table": a.get("data-table"),
                          "unit_col": a.get("data-unit-col") == "1", "head": [], "rows": [],
                          "compare": a.get("data-compare") == "1",
                          "values": "values" in (a.get("class") or "")}
        elif tag == "tr" and self.table is not None:
            self.row = []
        elif tag in ("td", "th") and self.table is not None:
            self.cell = {"tag": tag, "attrs": a, "text": ""}
        elif tag == "dl" and "keys" in (a.get("class") or ""):
            self.dl_item = a.get("data-item")
        elif tag == "dd" and self.dl_item is not None:
            self.text = {"key": a.get("data-key"), "text": ""}

    def handle_data(self, data):
        if self.cell is not None:
            self.cell["text"] += data
        if self.text is not None:
            self.text["text"] += data

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self.cell is not None:
            self.row.append(self.cell)
            self.cell = None
        elif tag == "tr" and self.table is not None:
            if self.row and all(c["tag"] == "th" for c in self.row) and not self.table["head"]:
                self.table["head"] = [c["text"].strip() for c in self.row]
            else:
                self.table["rows"].append(self.row)
        elif tag == "table" and self.table is not None:
            self.tables.append(self.table)
            self.table = None
        elif tag == "dd" and self.text is not None:
            self.values.append((self.dl_item, self.text["key"], self.text["text"].strip()))
            self.text = None
        elif tag == "dl":
            self.dl_item = None


class Checker:
    def __init__(self, exe, vehicle, units=None, system=None, sets=()):
        self.exe, self.vehicle, self.units, self.sets = exe, vehicle, units, list(sets)
        self.system = system or units
        self.cache = {}
        self.failures, self.checked = [], 0

    def data(self, item):
        if item not in self.cache:
            cmd = [self.exe, "data", item, "-v", self.vehicle, "--format", "json"]
            if self.units:
                cmd += ["--set", "vehicle.units=" + self.units]
            for s in self.sets:
                cmd += ["--set", s]
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            self.cache[item] = json.loads(out)
        return self.cache[item]

    def compare(self, where, shown, unit, si_value, data_unit, name=""):
        if data_unit == "N" and WEIGHT_NAME.search(name or "") and unit not in WEIGHT_UNITS:
            self.failures.append("%s: the weight %r is shown in %r, not kg or lb" %
                                 (where, name, unit))
            return
        try:
            got = si_of_display(shown, unit, data_unit)
        except KeyError as e:
            self.failures.append("%s: %s" % (where, e))
            return
        want = si_of_data(si_value, data_unit)
        self.checked += 1
        if not math.isclose(got, want, rel_tol=1e-3, abs_tol=1e-12):
            self.failures.append("%s: page shows %g %s = %g SI, data says %g %s" %
                                 (where, shown, unit, got, si_value, data_unit))

    def table(self, t):
        if t["values"]:
            return self.family(t)
        if not t["item"] or not t["table"]:
            return  # the vehicle parameters table: as given in the file, not a data export
        d = self.data(t["item"])
        tabs = [x for x in d["tables"] if x["name"] == t["table"]]
        if not tabs:
            self.failures.append("%s: no table %s in its data" % (t["item"], t["table"]))
            return
        dt = tabs[0]
        cols = [c["name"].lower() for c in dt["columns"]]
        unit_col = cols.index("unit") if t["unit_col"] else None
        shown_unit_col = None
        if t["unit_col"]:
            shown_unit_col = [h.lower() for h in t["head"]].index("unit")
        # A weight shown as its mass must not repeat the mass row above it word for word
        # ("sprung mass for 1 Hz 377.4 kg" then "sprung weight for 1 Hz 377.4 kg").
        prev = None
        for row in t["rows"]:
            label = row[0]["text"].strip() if row else ""
            shown = [c["text"].strip() for c in row[1:]]
            if (prev and WEIGHT_NAME.search(label) and "mass" in prev[0] and shown == prev[1]
                    and any(u in shown for u in WEIGHT_UNITS)):
                self.failures.append("%s/%s (%s): %r repeats %r" %
                                     (t["item"], t["table"], self.vehicle, label, prev[0]))
            prev = (label, shown)
        for row in t["rows"]:
            for ci, cell in enumerate(row):
                ref = cell["attrs"].get("data-ref")
                text = cell["text"].strip()
                value, _ = parse_number(text)
                if not ref:
                    if value is not None and "n" in (cell["attrs"].get("class") or "").split():
                        self.failures.append("%s/%s: number %r without data-ref" %
                                             (t["item"], t["table"], text))
                    continue
                r, c = (int(x) for x in ref.split(","))
                si_value = dt["rows"][r][c]
                where = "%s/%s row %d col %d (%s)" % (t["item"], t["table"], r, c, self.vehicle)
                if si_value is None or value is None:
                    self.failures.append("%s: %r vs %r" % (where, text, si_value))
                    continue
                col_unit = dt["columns"][c]["unit"]
                if t["table"] in MATRICES:
                    # each entry names its unit; the document's system, not SI, for a
                    # non-zero one
                    _, unit = parse_number(text)
                    if value != 0 and not unit:
                        self.failures.append("%s: matrix entry %r without a unit" % (where, text))
                    if unit in FOREIGN.get(self.system, ()):
                        self.failures.append("%s: %r in a %s document" % (where, text,
                                                                          self.system))
                    self.compare(where, value, unit, si_value, col_unit)
                    continue
                if unit_col is not None and not (col_unit and col_unit != "1"):
                    # the row's unit, unless the column has one of its own ("at (s)")
                    data_unit = dt["rows"][r][unit_col]
                    unit = row[shown_unit_col]["text"].strip()
                    name = str(dt["rows"][r][0])
                else:
                    data_unit = col_unit
                    unit = header_unit(t["head"][ci])
                    name = dt["columns"][c]["name"]
                self.compare(where, value, unit, si_value, data_unit, name)

    def family(self, t):
        d = self.data(t["item"])
        for row in t["rows"]:
            for ci, cell in enumerate(row):
                key = cell["attrs"].get("data-key")
                if not key:
                    continue
                value, _ = parse_number(cell["text"])
                info = d["scalar_info"][key]
                where = "%s value %s (%s)" % (t["item"], key, self.vehicle)
                if value is None:
                    if d["scalars"][key] is not None:
                        self.failures.append("%s: %r not a number" % (where, cell["text"]))
                    continue
                self.compare(where, value, header_unit(t["head"][ci]), d["scalars"][key],
                             info["unit"], key)

    def value(self, item, key, text):
        where = "%s value %s (%s)" % (item, key, self.vehicle)
        if not key:
            self.failures.append("%s: a value without data-key: %r" % (where, text))
            return
        d = self.data(item)
        value, unit = parse_number(text)
        if value is None:
            self.failures.append("%s: %r is not a number" % (where, text))
            return
        self.compare(where, value, unit, d["scalars"][key], d["scalar_info"][key]["unit"], key)


# Units a document of one system must not show for a kind that has a display unit.
FOREIGN = {
    "imperial": {"mm", "m", "kg", "N", "km/h", "m/s", "m/s²", "N/mm", "N/m", "N·s/m", "kg·m²",
                 "cycle/m", "mm²", "m²", "kg·m", "N/rad", "N·m/rad", "N·s/rad", "N·m·s/rad"},
    "si": {"in", "ft", "lb", "mph", "in/s²", "ft/s²", "lb/in", "lb·s/in", "lb·ft·s²",
           "cycle/ft", "in²", "ft²", "N/m", "m/s", "rad", "lb·s²", "lb/rad", "lb·ft/rad",
           "lb·s/rad", "lb·ft·s/rad"},
}


# Units of the other system in the text a reader sees (tables, captions, value lists,
# paragraphs, notes): distinctive spellings anywhere, short ones after a number or alone in
# brackets (a header's unit). A paragraph that states a standard's own unit beside the
# document's (ISO 8608's m³ at 0.1 cycle/m) and the course profile's errata appendix, which
# quotes each source in the source's units, are the places allowed.
_ANY = {
    "imperial": ["cycle/m", "m/cycle", "km/h", "m/s²", "N/mm", "N·s/m", "kg·m²", "m²/(cycle/m)",
                 "N·m/rad", "N·m·s/rad", "mm²"],
    "si": ["mph", "cycle/ft", "ft/cycle", "in/s²", "ft/s²", "lb/in", "lb·s/in", "lb·ft·s²",
           "ft²", "in²", "ft²/(cycle/ft)", "lb·s²", "lb·ft/rad"],
}
_SHORT = {"imperial": ["mm", "m", "kg", "N", "m²", "m³"], "si": ["in", "ft", "lb", "lbf"]}


def foreign_units_in_text(html_text, system):
    """(unit, context) for each unit of the other system in the visible text."""
    from visible_text import Visible
    page = Visible()
    page.feed(html_text)
    text = page.text(without_standard=True)
    found = []
    for u in _ANY.get(system, ()):
        for m in re.finditer(r"(?<![\w/·])%s(?![\w/²³·])" % re.escape(u), text):
            found.append((u, text[max(0, m.start() - 40):m.end() + 20]))
    for u in _SHORT.get(system, ()):
        rx = r"(?:\d\s?|\()%s(?![\w/²³·(])(?!\s?/)" % re.escape(u)
        for m in re.finditer(rx, text):
            if m.group(0).startswith("(") and not text[m.end():m.end() + 1] == ")":
                continue
            found.append((u, text[max(0, m.start() - 40):m.end() + 20]))
    return [(u, c.replace("\n", " | ")) for u, c in found]


def unit_system(exe, vehicle):
    if os.path.exists(vehicle) and ("/" in vehicle or vehicle.endswith(".ini")):
        with open(vehicle, encoding="utf-8") as f:
            shown = f.read()
    else:
        shown = subprocess.run([exe, "vehicle", "show", vehicle], capture_output=True,
                               text=True, check=True).stdout
    m = re.search(r"^units\s*=\s*(\w+)", shown, re.M)
    return m.group(1) if m else "imperial"


def study_keys(exe, vehicle):
    """The [study] keys the vehicle gives, as --set assignments ("study.speed=66.5 mph")."""
    shown = subprocess.run([exe, "vehicle", "show", vehicle], capture_output=True, text=True,
                           check=True).stdout
    m = re.search(r"^\[study\]\n(.*?)(?=^\[|\Z)", shown, re.M | re.S)
    sets = []
    for line in (m.group(1).splitlines() if m else []):
        kv = re.match(r"^\s*([a-z_0-9]+)\s*=\s*(.*?)\s*$", line)
        if kv:
            sets.append("study.%s=%s" % (kv.group(1), kv.group(2)))
    return sets


def check_compare(exe, work, pair):
    """The comparison report of BASE+CANDIDATE: every base and candidate value of its results
    tables against each vehicle's data, in the unit of the row; the candidate's data at the
    base's study conditions (the base's [study] keys set on it), as the comparison makes it."""
    base, cand = pair.split("+", 1)
    out = os.path.join(work, "compare-" + "-".join(
        os.path.splitext(os.path.basename(x))[0] for x in (base, cand)))
    subprocess.run([exe, "report", "-q", "-v", base, "-v", cand, "-o", out], check=True)
    page = Page()
    with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
        page.feed(f.read())
    units = unit_system(exe, base)
    # the comparison evaluates the candidate at the base's study conditions
    ck = {"base": Checker(exe, base, units),
          "candidate": Checker(exe, cand, units, sets=study_keys(exe, base))}
    failures, checked = [], 0
    for t in page.tables:
        if not t["compare"]:
            continue
        ui = [h.lower() for h in t["head"]].index("unit")
        for row in t["rows"]:
            unit = row[ui]["text"].strip()
            if unit in FOREIGN.get(units, ()):
                failures.append("compare %s: %s shown in %s in a %s document" %
                                (t["item"], row[0]["text"].strip(), unit, units))
            for cell in row:
                key, side = cell["attrs"].get("data-key"), cell["attrs"].get("data-side")
                if not key:
                    continue
                c = ck[side]
                d = c.data(t["item"])
                value, _ = parse_number(cell["text"])
                si = d["scalars"].get(key)
                where = "compare %s %s value %s (%s)" % (t["item"], side, key, c.vehicle)
                if value is None or si is None:
                    if (value is None) != (si is None):
                        failures.append("%s: %r vs %r" % (where, cell["text"], si))
                    continue
                c.compare(where, value, unit, si, d["scalar_info"][key]["unit"], key)
    for c in ck.values():
        failures += c.failures
        checked += c.checked
    print("%s: %d numbers checked, %d wrong" % (pair, checked, len(failures)))
    if checked < 100:
        failures.append("%s: only %d numbers found on the page" % (pair, checked))
    return failures, checked


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    exe, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    failures, total = [], 0
    for vehicle in sys.argv[3:]:
        if "+" in vehicle:
            f, n = check_compare(exe, work, vehicle)
            failures += f
            total += n
            continue
        out = os.path.join(work, os.path.splitext(os.path.basename(vehicle))[0])
        subprocess.run([exe, "report", "-q", "-v", vehicle, "-o", out], check=True)
        page = Page()
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            page.feed(f.read())
        ck = Checker(exe, vehicle, system=unit_system(exe, vehicle))
        with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
            for unit, where in foreign_units_in_text(f.read(), ck.system):
                ck.failures.append("%s: %s in the visible text of a %s report: ...%s..." %
                                   (vehicle, unit, ck.system, where))
        for t in page.tables:
            ck.table(t)
        for item, key, text in page.values:
            ck.value(item, key, text)
        print("%s: %d numbers checked, %d wrong" % (vehicle, ck.checked, len(ck.failures)))
        if ck.checked < 50:
            ck.failures.append("%s: only %d numbers found on the page" % (vehicle, ck.checked))
        failures += ck.failures
        total += ck.checked
    for f in failures[:60]:
        print("FAIL " + f)
    print("%d numbers checked, %d failures" % (total, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
