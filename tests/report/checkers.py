#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The third-party checkers of the document tests, installed into the build tree at configure
time (checkers/package.json, versions pinned in its package-lock.json): where one is absent
the test skips with a note, except under CI, which installs them, where that is a failure."""
import os
import sys


def in_ci():
    return os.environ.get("CI", "").lower() not in ("", "0", "false", "no")


def require(path, what, how):
    """Exit 77 (skip) when PATH is missing, or 1 under CI."""
    if path and os.path.exists(path):
        return path
    msg = "%s not found (%s): %s" % (what, path or "not configured", how)
    if in_ci():
        print("FAIL: " + msg + "; CI installs it, so this check must run")
        sys.exit(1)
    print("SKIP: " + msg)
    sys.exit(77)
