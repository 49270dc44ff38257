#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every HTML document flatride writes passes the W3C Nu HTML Checker with no error.

usage: html_check_test.py DOCUMENTS_DIR VNU_JAR [JAVA]

Checks the documents report_documents.py wrote into DOCUMENTS_DIR (the ctest fixture), all in
one run of the checker (one JVM start), markup and the CSS of their <style> elements. Any
error fails, and there is no allow-list: the equations are MathML set with MathML's own
displaystyle attribute, so the styles need none of the MathML Core CSS (display: math,
math-style) that the checker's CSS profile does not know yet.
Exit 77 (skip) when Java or the checker is absent, except under CI (see checkers.py).
"""
import json
import shutil
import subprocess
import sys

import checkers
import report_documents


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    docs = report_documents.load(sys.argv[1])
    jar = checkers.require(sys.argv[2], "the Nu HTML Checker (vnu.jar)",
                           "the npm package vnu-jar, installed by cmake with npm")
    java = checkers.require(sys.argv[3] if len(sys.argv) > 3 else shutil.which("java"),
                            "java", "apt-get install default-jre-headless")
    files = [d["html"] for d in docs]
    r = subprocess.run([java, "-jar", jar, "--format", "json", "--stdout"] + files,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        messages = json.loads(r.stdout)["messages"]
    except (ValueError, KeyError):
        print("FAIL: the checker wrote no report (exit %d): %s" % (r.returncode, r.stderr[-2000:]))
        return 1
    name = {d["html"]: d["name"] for d in docs}
    errors, notes = [], {}
    for m in messages:
        if m.get("type") == "info":
            # warnings and notes, not errors: the trailing slash of void elements stays (the
            # pages are polyglot markup, which test_report_build parses as XML too)
            notes[m.get("message")] = notes.get(m.get("message"), 0) + 1
            continue
        where = name.get(m.get("url", "").replace("file:", "", 1), m.get("url", "?"))
        errors.append("%s:%s: %s: %s" % (where, m.get("lastLine", "?"), m.get("type"),
                                         m.get("message")))
    for text, n in sorted(notes.items()):
        print("note (%d times): %s" % (n, text))
    for e in errors:
        print("FAIL: " + e)
    print("Nu HTML Checker: %d documents, %d errors" % (len(files), len(errors)))
    return 1 if errors or r.returncode not in (0, 1) else 0


if __name__ == "__main__":
    sys.exit(main())
