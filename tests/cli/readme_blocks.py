#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every command block of the README that a user would paste is run, or checked, here.

usage: readme_blocks.py FLATRIDE SOURCE_DIR

Each ```sh block is one of:
  - an example marked `<!-- example: NAME -->`: run by the test whose script extracts NAME
    with readme_block.sh (the ssh and Slurm engines); this test checks that such a test exists;
  - a set-up block (it runs apt-get as root): checked structurally. Its package list must be
    the one .ci/packages.txt gives it (build packages for the set-up line and the CI recipe,
    build + test packages for the test command, the block that runs ctest, whose copy in
    .ci/run must be the same), and a block that only builds must configure with
    -DBUILD_TESTING=OFF (the tests' packages are not installed there);
  - anything else: run as written with bash -e, flatride on PATH, in a scratch folder holding
    the files the blocks name (vehicle files, jobs.txt, the README's own checks.txt), with the
    sizes of the few long studies made small by substitutions listed below, each of which must
    still match the README's text.
The ```yaml CI recipe is checked like a set-up block, and its flatride line is run as written
(./build/stage/bin/flatride is the build's binary there).
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# README text -> what the test runs instead: the large studies made small (same commands).
SMALLER = [
    ("rear.ride_rate=10..60kN/m:1000", "rear.ride_rate=10..60kN/m:12"),
    ("front.ride_rate=10..60kN/m:1000", "front.ride_rate=10..60kN/m:12"),
]

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def blocks(readme_lines):
    """(lang, marker, first_line_no, text) of every fenced block."""
    out, i = [], 0
    while i < len(readme_lines):
        m = re.match(r"^```(\w*)$", readme_lines[i])
        if not m:
            i += 1
            continue
        lang = m.group(1)
        prev = readme_lines[i - 1] if i else ""
        mm = re.match(r"^<!-- example: (\S+) -->$", prev)
        start, body = i + 1, []
        i += 1
        while i < len(readme_lines) and readme_lines[i] != "```":
            body.append(readme_lines[i])
            i += 1
        out.append((lang, mm.group(1) if mm else None, start + 1, "\n".join(body)))
        i += 1
    return out


def read_packages(path):
    roles = {}
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) != 2 or parts[0] not in ("build", "test", "test-if-missing"):
            fail(f"{path}:{n}: want 'build|test|test-if-missing PACKAGE', got '{line}'")
            continue
        roles.setdefault(parts[0], []).append(parts[1])
    for role, pkgs in roles.items():
        if len(set(pkgs)) != len(pkgs):
            fail(f"{path}: a package listed twice under {role}")
    return roles


def apt_installs(text):
    """The package lists of every `apt-get install -y ...` in text, in order."""
    lists = []
    for m in re.finditer(r"apt-get install -y ([^&|;}\n]*)", text):
        lists.append(m.group(1).split())
    return lists


def same(where, got, want):
    g, w = set(got), set(want)
    if g != w or len(got) != len(set(got)):
        missing, extra = sorted(w - g), sorted(g - w)
        fail(f"{where}: packages differ from .ci/packages.txt (missing {missing}, not listed {extra})")
    else:
        print(f"ok: {where}: the {len(got)} packages of .ci/packages.txt")


def check_setup_block(where, text, roles):
    lists = apt_installs(text)
    build, test = roles.get("build", []), roles.get("test", [])
    if not lists:
        fail(f"{where}: a set-up block without an apt-get install")
        return
    full = "ctest" in text  # the test command builds and runs the tests; the others only build
    same(where, lists[0], build + test if full else build)
    if full:
        if lists[1:] != [[p] for p in roles.get("test-if-missing", [])]:
            fail(f"{where}: the if-missing installs are {lists[1:]}, not {roles.get('test-if-missing')}")
        for p in roles.get("test-if-missing", []):
            if f"command -v {p} >/dev/null || apt-get install -y {p}" not in text:
                fail(f"{where}: {p} is not installed only when missing")
    elif len(lists) > 1:
        fail(f"{where}: more than one apt-get install")
    for cfg in re.findall(r"cmake -S \S+ -B \S+[^&\n]*", text):
        if not full and "-DBUILD_TESTING=OFF" not in cfg:
            fail(f"{where}: '{cfg}' configures the tests, whose packages (libcmocka-dev) only "
                 "the test command installs: add -DBUILD_TESTING=OFF")


def fixtures(work, flatride, readme_blocks_list):
    def run(args, out=None):
        with open(out, "w") if out else open(os.devnull, "w") as f:
            subprocess.run([flatride] + args, stdout=f, check=True, cwd=work)

    for name in ("mycar.ini", "base.ini", "car.ini"):
        run(["vehicle", "show", "jaguar"], os.path.join(work, name))
    cand = open(os.path.join(work, "base.ini")).read()
    cand = re.sub(r"(?m)^(\[rear\][^\[]*?ride_rate = )[^\n;]*", r"\g<1>2500 lb/ft ", cand, count=1)
    open(os.path.join(work, "candidate.ini"), "w").write(cand)
    os.makedirs(os.path.join(work, "cars"))
    shutil.copy(os.path.join(work, "mycar.ini"), os.path.join(work, "cars", "mycar.ini"))
    open(os.path.join(work, "jobs.txt"), "w").write(
        "figure gain -v car.ini -o gain-batch.png --width 320 --height 200\n"
        "data bounce-pitch -v car.ini --format json -o bounce.json\n"
        "figure modes -v jaguar -o modes-batch.svg\n")
    # the README's own check list (its ```text block starting "# checks.txt"), recorded
    lists = [b[3] for b in readme_blocks_list if b[0] == "text" and b[3].startswith("# checks.txt")]
    if len(lists) != 1:
        fail(f"want one ```text block starting '# checks.txt', found {len(lists)}")
        return
    open(os.path.join(work, "checks.txt"), "w").write(lists[0] + "\n")
    run(["check", "--list", "checks.txt", "--update", "-o", "out/check-record"])
    # the CI recipe's ./build/stage/bin/flatride is this build's
    os.makedirs(os.path.join(work, "build", "stage", "bin"))
    os.symlink(flatride, os.path.join(work, "build", "stage", "bin", "flatride"))


def run_block(where, text, work, env):
    for old, new in SMALLER:
        if old in text:
            text = text.replace(old, new)
    folder = tempfile.mkdtemp(prefix="block-", dir=work)
    for f in os.listdir(work):
        p = os.path.join(work, f)
        if f.startswith("block-") or f == "out":
            continue
        dst = os.path.join(folder, f)
        if os.path.isdir(p) and not os.path.islink(p):
            shutil.copytree(p, dst, symlinks=True)
        else:
            shutil.copy(p, dst, follow_symlinks=False)
    t0 = time.monotonic()
    r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", text], cwd=folder, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    dt = time.monotonic() - t0
    if r.returncode != 0:
        fail(f"{where}: exit {r.returncode}:\n{r.stdout[-3000:]}")
    else:
        print(f"ok: {where} ran ({dt:.1f} s)")


def main():
    flatride = os.path.abspath(sys.argv[1])
    src = os.path.abspath(sys.argv[2])
    readme = open(os.path.join(src, "README.md"), encoding="utf-8").read().split("\n")
    roles = read_packages(os.path.join(src, ".ci", "packages.txt"))
    all_blocks = blocks(readme)
    for old, _ in SMALLER:
        if not any(old in b[3] for b in all_blocks):
            fail(f"the README no longer has '{old}' (update SMALLER in this test)")

    # .ci/run's copy of the test command, checked like the README's
    ci = open(os.path.join(src, ".ci", "run"), encoding="utf-8").read()
    m = re.search(r"# BEGIN README TEST COMMAND\n(.*)\n# END README TEST COMMAND", ci)
    if not m:
        fail(".ci/run: no README TEST COMMAND block")
    else:
        check_setup_block(".ci/run", m.group(1), roles)

    tests_dir = os.path.join(src, "tests")
    scripts = ""
    for root, _, files in os.walk(tests_dir):
        for f in files:
            if f.endswith(".sh"):
                scripts += open(os.path.join(root, f), encoding="utf-8", errors="replace").read()

    work = tempfile.mkdtemp(prefix="flatride-readme-")
    try:
        fixtures(work, flatride, all_blocks)
        env = dict(os.environ)
        env["PATH"] = os.path.dirname(flatride) + os.pathsep + env.get("PATH", "")
        env["XDG_CACHE_HOME"] = os.path.join(work, "cache")
        n_run = n_set_up = n_examples = 0
        have_parallel = shutil.which("parallel") is not None
        for lang, marker, line, text in all_blocks:
            where = f"README.md:{line}"
            if lang == "yaml":
                check_setup_block(where, text, roles)
                n_set_up += 1
                for cmd in re.findall(r"^\s*- (\./build/stage/bin/flatride .*)$", text, re.M):
                    run_block(where + " (its flatride line)", cmd, work, env)
                    n_run += 1
                continue
            if lang != "sh":
                continue
            if marker:
                n_examples += 1
                if not re.search(r"readme_block\.sh\"? +\"?\$readme\"? +" + re.escape(marker) + r"\b",
                                 scripts):
                    fail(f"{where}: example '{marker}' is run by no test (readme_block.sh ... {marker})")
                else:
                    print(f"ok: {where}: example '{marker}' is run by its engine test")
                continue
            if "apt-get" in text:
                check_setup_block(where, text, roles)
                n_set_up += 1
                continue
            if "parallel " in text and not have_parallel:
                if os.environ.get("CI") == "true":
                    fail(f"{where}: GNU Parallel is missing (Debian package parallel)")
                else:
                    print(f"SKIP: {where}: GNU Parallel is missing")
                continue
            run_block(where, text, work, env)
            n_run += 1
        print(f"{n_run} blocks run, {n_set_up} set-up blocks checked, {n_examples} examples "
              f"left to their tests, {len(failures)} failed")
        if n_set_up < 3:
            fail(f"found {n_set_up} set-up blocks (want the set-up line, the test command, the CI recipe)")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
