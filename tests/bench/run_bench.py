#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""flatride against matplotlib, gnuplot and PLplot on the standard chart, in one run.

  tests/bench/run_bench.py [--build DIR] [-n RUNS]

Workloads (architecture notes, "Benchmark workload"):
  1. one standard chart (1600x1000, 3 curves x 2000 points), whole process;
  2. the 12-chart report workload (damping sets z0 = 0.20 + 0.025 k), whole process;
  3. flatride per figure inside one process (bench_figures), stage by stage.
Each whole-process measurement alternates the tools run by run (A B C A B C ...) so that
drifts of this noisy machine hit all of them alike; medians and ratios are printed, with
peak RSS. The competitors come from ../shared/anchors beside the checkout; where that is
absent (a user's machine) or a tool is not installed, it is skipped with a note.
Standard library only.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
ANCHORS = os.path.join(os.path.dirname(REPO), "shared", "anchors")


def run_once(cmd, cwd=None):
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {code}: {err.strip()[:300]}")
    return wall, ru.ru_maxrss / 1024.0


def measure(tools, runs):
    """tools: list of (name, cmd). Returns {name: (walls, peaks)} after one warm-up each."""
    for _, cmd in tools:
        run_once(cmd)
    res = {name: ([], []) for name, _ in tools}
    for _ in range(runs):
        for name, cmd in tools:
            w, m = run_once(cmd)
            res[name][0].append(w)
            res[name][1].append(m)
    return res


def report(title, res, ref="flatride"):
    print(f"\n== {title} ==")
    print(f"  {'tool':<22} {'median s':>9} {'min s':>8} {'max s':>8} {'peak MiB':>9} {'tool/flatride':>14}")
    base = statistics.median(res[ref][0]) if ref in res else None
    for name, (walls, peaks) in res.items():
        med = statistics.median(walls)
        ratio = f"{med / base:14.2f}" if base else ""
        print(f"  {name:<22} {med:9.3f} {min(walls):8.3f} {max(walls):8.3f} {max(peaks):9.1f} {ratio}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("-n", type=int, default=7)
    a = ap.parse_args()
    flatride = os.path.join(a.build, "stage", "bin", "flatride")
    bench_inproc = os.path.join(a.build, "stage", "bin", "bench_figures")
    if not os.access(flatride, os.X_OK):
        sys.exit(f"run_bench: {flatride} not built (cmake --build {a.build})")
    out = tempfile.mkdtemp(prefix="flatride-bench-")
    batch12 = os.path.join(out, "report12.batch")
    with open(batch12, "w") as f:
        for k in range(12):
            z_centre = 0.30 + 0.025 * k  # curves at z0, z0 + 0.1, z0 + 0.2 with z0 = 0.20 + 0.025 k
            f.write(f"figure bench-gain --set quarter.damping_ratio={z_centre:.4f} "
                    f"-o {out}/fr_report_{k:02d}.png\n")

    one = [("flatride", [flatride, "figure", "bench-gain", "-o", f"{out}/fr_gain.png"])]
    twelve = [("flatride", [flatride, "batch", batch12])]
    py = "/usr/bin/python3"
    if not os.path.isdir(ANCHORS):
        print(f"note: {ANCHORS} not found: competitors skipped, flatride only")
    else:
        have_mpl = subprocess.run([py, "-c", "import matplotlib"], capture_output=True).returncode == 0
        if have_mpl:
            mpl = os.path.join(ANCHORS, "mpl_gain.py")
            one.append(("matplotlib (Agg)", [py, mpl, "--charts", "1", "--out", out]))
            twelve.append(("matplotlib (Agg)", [py, mpl, "--charts", "12", "--out", out]))
        else:
            print("note: matplotlib not installed (apt-get install python3-matplotlib): skipped")
        if shutil.which("gnuplot"):
            gp = os.path.join(ANCHORS, "gain.gp")
            one.append(("gnuplot (pngcairo)", ["gnuplot", "-e", f"nch=1; outdir='{out}'", gp]))
            twelve.append(("gnuplot (pngcairo)", ["gnuplot", "-e", f"nch=12; outdir='{out}'", gp]))
        else:
            print("note: gnuplot not installed (apt-get install gnuplot-nox): skipped")
        plbin = os.path.join(out, "plplot_gain")
        pc = subprocess.run(["pkg-config", "--cflags", "--libs", "plplot"], capture_output=True, text=True)
        if pc.returncode == 0:
            subprocess.run(["cc", "-O2", "-o", plbin, os.path.join(ANCHORS, "plplot_gain.c")]
                           + pc.stdout.split() + ["-lm"], check=True)
            one.append(("PLplot (cairo)", [plbin, "1", out]))
            twelve.append(("PLplot (cairo)", [plbin, "12", out]))
        else:
            print("note: PLplot not installed (apt-get install libplplot-dev plplot-driver-cairo): skipped")

    print(f"flatride benchmark: {a.n} runs per tool after one warm-up, tools alternating")
    report("1. one standard chart, whole process", measure(one, a.n))
    report("2. 12-chart report workload, whole process", measure(twelve, a.n))
    if os.access(bench_inproc, os.X_OK):
        print("\n== 3. flatride per figure, in one process ==")
        sys.stdout.flush()
        subprocess.run([bench_inproc, "40", out], check=True)
    print("\nTargets: per figure <= 25 ms in process; one chart no slower than gnuplot; "
          "12 charts <= 0.4 s whole process; peak memory <= 150 MB.")
    shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
