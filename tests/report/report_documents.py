#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write one of every kind of HTML document flatride makes, for the checks that read them.

usage: report_documents.py FLATRIDE_BINARY WORK_DIR [TEMPLATES_DIR]

Into WORK_DIR (emptied first): the report in both profiles and both unit systems (the Jaguar,
imperial; the Clio, SI), the self-contained report, the slide decks (the Jaguar's with PNG and
with SVG figures, the course car's, an SI car's), the comparison report and the two pages of
`flatride check` (figures that changed, with baseline and difference pictures; another
renderer, pixels not compared). WORK_DIR/documents.json lists them: name, kind (report,
slides, compare, check) and the path of the HTML file. The browser test, the accessibility
test and the HTML checker test read that list (the ctest fixture report_documents).
"""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys

# name -> (kind, arguments after `flatride report`)
REPORTS = {
    "report": ("report", ["-v", "jaguar"]),
    "report-review": ("report", ["-v", "jaguar", "--profile", "review"]),
    "report-si": ("report", ["-v", "clio", "--profile", "review"]),
    "report-si-course": ("report", ["-v", "clio", "--profile", "course"]),
    "single": ("report", ["-v", "jaguar", "--self-contained"]),
    "slides": ("slides", ["-v", "jaguar", "--template", "slides"]),
    "slides-course": ("slides", ["-v", "course", "--template", "slides"]),
    "slides-si": ("slides", ["-v", "{si_car}", "--template", "slides"]),
    "slides-svg": ("slides", ["-v", "jaguar", "--template", "slides", "--figures", "svg"]),
    "compare": ("compare", ["-v", "jaguar", "-v", "clio"]),
}

CHECK_LIST = """\
# two cars of the user's, one figure of a built-in
figure gain -v changed.ini --width 480 --height 300
figure step-quarter -v edited.ini --width 480 --height 300
figure contact-unsprung -v slide28 --width 480 --height 300
"""


def run(cmd, cwd=None, want=0):
    r = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, SOURCE_DATE_EPOCH="1765670400"),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != want:
        sys.exit("%s: exit %d, expected %d\n%s%s" % (" ".join(cmd), r.returncode, want,
                                                      r.stdout, r.stderr))
    return r


def check_pages(flatride, work):
    """The diff page of a run where figures changed, and the page of another renderer."""
    d = os.path.join(work, "check-run")
    os.makedirs(d)
    course = run([flatride, "vehicle", "show", "course"]).stdout
    for name in ("changed", "edited"):
        with open(os.path.join(d, name + ".ini"), "w") as f:
            f.write(re.sub(r"(?m)^name = .*$", "name = " + name, course))
    with open(os.path.join(d, "checks.txt"), "w") as f:
        f.write(CHECK_LIST)
    check = [flatride, "check", "--list", "checks.txt"]
    run(check + ["--update", "--baseline", "base", "-o", "rec"], cwd=d)
    # Another renderer: every figure "pixels not compared" (the manifest names another one).
    with open(os.path.join(d, "checks.json")) as f:
        manifest = f.read()
    with open(os.path.join(d, "other.json"), "w") as f:
        f.write(re.sub(r'"renderer": ".*"', '"renderer": "another renderer"', manifest))
    run(check + ["--manifest", "other.json", "-o", os.path.join(work, "check-renderer")], cwd=d)
    # Both cars edited; the manifest told that changed.ini is unchanged, so its figure stands
    # for a change in the code (data and pixels changed, with a difference picture), while
    # edited.ini's is an input change.
    for name in ("changed", "edited"):
        path = os.path.join(d, name + ".ini")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(re.sub(r"(?m)^damping_ratio = .*$", "damping_ratio = 0.45", text, count=1))

    with open(os.path.join(d, "changed.ini"), "rb") as f:
        new_sha = hashlib.sha256(f.read()).hexdigest()
    manifest = re.sub(r'("input": "changed.ini",\s*"input_sha256": ")[0-9a-f]*"',
                      lambda m: m.group(1) + new_sha + '"', manifest)
    with open(os.path.join(d, "checks.json"), "w") as f:
        f.write(manifest)
    run(check + ["--baseline", "base", "-o", os.path.join(work, "check")], cwd=d, want=1)
    page = os.path.join(work, "check", "index.html")
    with open(page) as f:
        html = f.read()
    if ".diff.png" not in html or "input changed" not in html:
        sys.exit("%s: expected a difference picture and an input change" % page)
    return [("check", "check", page),
            ("check-renderer", "check", os.path.join(work, "check-renderer", "index.html"))]


def build(flatride, work, templates=None, src=None):
    flatride = os.path.abspath(flatride)  # the check pages are made in a directory of their own
    src = src or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    si_car = os.path.join(src, "tests", "report", "cars", "si_hatch.ini")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    docs = []
    for name, (kind, args) in REPORTS.items():
        out = os.path.join(work, name)
        cmd = [flatride, "report"] + [a.format(si_car=si_car) for a in args]
        cmd += ["-o", out, "--quiet"] + (["--templates", templates] if templates else [])
        run(cmd)
        docs.append((name, kind, os.path.join(out, "index.html")))
    docs += check_pages(flatride, work)
    listing = [{"name": n, "kind": k, "html": h} for n, k, h in docs]
    with open(os.path.join(work, "documents.json"), "w") as f:
        json.dump(listing, f, indent=1)
    return listing


def load(work):
    """The list a build wrote (the fixture ran first)."""
    path = os.path.join(work, "documents.json")
    if not os.path.exists(path):
        sys.exit("%s: no documents (run report_documents.py first)" % path)
    with open(path) as f:
        return json.load(f)


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    docs = build(sys.argv[1], os.path.abspath(sys.argv[2]),
                 sys.argv[3] if len(sys.argv) > 3 else None, os.environ.get("FLATRIDE_SOURCE_DIR"))
    print("%d documents in %s" % (len(docs), sys.argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
