#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""flatride against gnuplot, PLplot and matplotlib, every workload in one interleaved run.

  tests/bench/run_bench.py [--build DIR] [-n ROUNDS] [--no-matplotlib] [--numfmt COUNT]
                           [--sweep-map POINTS] [--before BUILD]

Workloads (architecture notes, "Benchmark workload"; issue 14's table), each a whole process:
  one    one standard chart (1600x1000, 3 curves x 2000 points)
  12     the 12-chart report workload (damping sets z0 = 0.20 + 0.025 k); flatride as one
         `flatride batch`
  report the default report (Jaguar: 21 figures, 12 tables, HTML), `flatride report --stats`
  data   `flatride data gain --format csv`
  --before BUILD adds another build's flatride (an older commit) to the same rounds and
  prints each workload before and after.
  sweep  bench_sweep: the bounce/pitch metrics over 20000 points in one process, as points
         per second of CPU (one core); --sweep-map POINTS also runs a two-key map of about
         POINTS points as `flatride sweep --shard K/2` shards through GNU Parallel on two
         cores, the run a user makes for a big study, and prints its wall time
Every round runs every command once, in the same order (A B C ... A B C ...), so that the
drifts of this shared machine hit all of them alike; only ratios within this run mean
anything. After one warm-up round (Mesa's shader cache and flatride's program cache are
then warm, as on any machine after the first run) it prints medians, peak RSS, each row of
the goals table as ratios to the tools that are installed, and flatride's phase split. The
competitors come from ../shared/anchors beside the checkout; where that is absent or a tool
is not installed, it is skipped with a note. Standard library only.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
ANCHORS = os.path.join(os.path.dirname(REPO), "shared", "anchors")


def run_once(cmd):
    """Wall seconds, peak RSS MiB and stderr of one process."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    err = p.stderr.read().decode(errors="replace")
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    p.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {code}: {err.strip()[:300]}")
    return wall, ru.ru_maxrss / 1024.0, err


def measure(jobs, rounds):
    """jobs: {key: cmd}. One warm-up round, then `rounds` interleaved rounds."""
    for cmd in jobs.values():
        run_once(cmd)
    res = {k: {"wall": [], "rss": [], "err": []} for k in jobs}
    for _ in range(rounds):
        for k, cmd in jobs.items():
            w, m, e = run_once(cmd)
            res[k]["wall"].append(w)
            res[k]["rss"].append(m)
            res[k]["err"].append(e)
    return res


def loadavg():
    """The 1, 5 and 15 minute load averages (this benchmark's own load is in them too)."""
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "unknown"


def med(res, key):
    return statistics.median(res[key]["wall"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("-n", type=int, default=5, help="rounds after the warm-up (default 5)")
    ap.add_argument("--no-matplotlib", action="store_true", help="skip matplotlib (slowest)")
    ap.add_argument("--numfmt", type=int, default=0, metavar="COUNT",
                    help="also compare the number formatter with its reference on COUNT doubles")
    ap.add_argument("--before", metavar="BUILD",
                    help="a build directory of an older commit, run in the same rounds")
    ap.add_argument("--sweep-map", type=int, default=0, metavar="POINTS",
                    help="also time a two-key sweep map of about POINTS points through GNU "
                         "Parallel (two shards)")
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

    jobs = {
        ("flatride", "one"): [flatride, "figure", "bench-gain", "-o", f"{out}/fr_gain.png"],
        ("flatride", "12"): [flatride, "batch", batch12],
        ("flatride", "report"): [flatride, "report", "--stats", "--quiet", "-o", f"{out}/report"],
        ("flatride", "data"): [flatride, "data", "gain", "--format", "csv", "-o", f"{out}/gain.csv"],
        ("flatride", "start"): [flatride, "figure", "--help"],
    }
    if a.before:
        old = os.path.join(a.before, "stage", "bin", "flatride")
        if not os.access(old, os.X_OK):
            sys.exit(f"run_bench: {old} not built")
        jobs[("before", "one")] = [old, "figure", "bench-gain", "-o", f"{out}/old_gain.png"]
        jobs[("before", "12")] = [old, "batch", batch12]
        jobs[("before", "report")] = [old, "report", "--stats", "--quiet", "-o", f"{out}/old_report"]
        jobs[("before", "data")] = [old, "data", "gain", "--format", "csv", "-o", f"{out}/old_gain.csv"]
    tools = []
    py = "/usr/bin/python3"
    if not os.path.isdir(ANCHORS):
        print(f"note: {ANCHORS} not found: competitors skipped, flatride only")
    else:
        if shutil.which("gnuplot"):
            gp = os.path.join(ANCHORS, "gain.gp")
            tools.append("gnuplot")
            jobs[("gnuplot", "one")] = ["gnuplot", "-e", f"nch=1; outdir='{out}'", gp]
            jobs[("gnuplot", "12")] = ["gnuplot", "-e", f"nch=12; outdir='{out}'", gp]
        else:
            print("note: gnuplot not installed (apt-get install gnuplot-nox): skipped")
        plbin = os.path.join(out, "plplot_gain")
        pc = subprocess.run(["pkg-config", "--cflags", "--libs", "plplot"], capture_output=True, text=True)
        if pc.returncode == 0:
            subprocess.run(["cc", "-O2", "-o", plbin, os.path.join(ANCHORS, "plplot_gain.c")]
                           + pc.stdout.split() + ["-lm"], check=True)
            tools.append("PLplot")
            jobs[("PLplot", "one")] = [plbin, "1", out]
            jobs[("PLplot", "12")] = [plbin, "12", out]
        else:
            print("note: PLplot not installed (apt-get install libplplot-dev plplot-driver-cairo): skipped")
        have_mpl = subprocess.run([py, "-c", "import matplotlib"], capture_output=True).returncode == 0
        if a.no_matplotlib:
            print("note: matplotlib skipped (--no-matplotlib)")
        elif have_mpl:
            mpl = os.path.join(ANCHORS, "mpl_gain.py")
            tools.append("matplotlib")
            jobs[("matplotlib", "one")] = [py, mpl, "--charts", "1", "--out", out]
            jobs[("matplotlib", "12")] = [py, mpl, "--charts", "12", "--out", out]
        else:
            print("note: matplotlib not installed (apt-get install python3-matplotlib): skipped")

    print(f"flatride benchmark: {a.n} interleaved rounds of {len(jobs)} processes after one warm-up")
    print(f"load average before: {loadavg()} ({os.cpu_count()} CPUs; other load slows every "
          "command alike, but a run with load well above 0 is not a quiet run)")
    sys.stdout.flush()
    res = measure(jobs, a.n)
    print(f"load average after:  {loadavg()}")

    print("\n== whole processes: median, min, max (s), peak RSS ==")
    for (tool, load), r in res.items():
        print(f"  {tool:<11} {load:<7} {statistics.median(r['wall']):7.3f} {min(r['wall']):7.3f} "
              f"{max(r['wall']):7.3f}   {max(r['rss']):6.1f} MiB")

    def ratio(fr_key, other):
        if other not in res:
            return None
        return med(res, fr_key) / med(res, other)

    def ratios(fr_key, others):
        parts = []
        for tool, load, label in others:
            q = ratio(fr_key, (tool, load))
            if q is not None:
                parts.append(f"{q:.2f}x {label}")
        return ", ".join(parts) if parts else "(no competitor installed)"

    goals = [
        ("one standard chart per process", ("flatride", "one"),
         [(t, "one", t) for t in tools], ("gnuplot", "one"), 0.7, "<= 0.7x gnuplot"),
        ("12 charts in one batch", ("flatride", "12"),
         [(t, "12", t + "-12") for t in tools], ("gnuplot", "12"), 0.25, "<= 0.25x gnuplot"),
        ("default Jaguar report", ("flatride", "report"),
         [(t, "12", t + "-12") for t in tools if t in ("gnuplot", "matplotlib")],
         ("gnuplot", "12"), 0.5, "<= 0.5x gnuplot-12"),
        ("data gain --format csv", ("flatride", "data"),
         [(t, "one", t + " one chart") for t in tools if t == "gnuplot"],
         ("gnuplot", "one"), 0.1, "<= 0.1x gnuplot one chart"),
    ]
    print("\n== goals (flatride / other, same run) ==")
    print(f"  {'workload':<32} {'flatride':>9}  {'ratios':<58} {'goal':<28} status")
    for name, key, others, ref, limit, goal in goals:
        q = ratio(key, ref)
        status = "n/a" if q is None else ("met" if q <= limit else "MISSED")
        print(f"  {name:<32} {med(res, key):8.3f}s  {ratios(key, others):<58} {goal:<28} {status}")
    stretch = ratio(("flatride", "one"), ("PLplot", "one"))
    if stretch is not None:
        print(f"  {'(stretch) one chart vs PLplot':<32} {'':>9}  {stretch:.2f}x PLplot{'':<46} "
              f"{'<= 1.0x PLplot':<28} {'met' if stretch <= 1.0 else 'missed'}")
    peak = max(res[("flatride", "report")]["rss"])
    # ru_maxrss is KiB; the goal's "150 MB" is read as MiB, the unit the README's table has
    # always been measured in (150 MiB = 157 MB).
    print(f"  {'report peak memory (max RSS)':<32} {peak:6.1f} MiB  ({peak * 1.048576:.0f} MB){'':<47} "
          f"{'<= 150 MiB':<28} {'met' if peak <= 150 else 'MISSED'}")

    if a.before:
        print("\n== before and after (same rounds): median s, peak MiB, ratio to gnuplot ==")
        for load in ("one", "12", "report", "data"):
            ref = ("gnuplot", "12" if load in ("12", "report") else "one")
            row = f"  {load:<7}"
            for who in ("before", "flatride"):
                q = ratio((who, load), ref)
                row += (f"  {who if who == 'before' else 'after'} {med(res, (who, load)):6.3f} s "
                        f"{max(res[(who, load)]['rss']):6.1f} MiB"
                        + (f" {q:.2f}x" if q is not None else ""))
            print(row)
    one_peak = max(res[("flatride", "one")]["rss"])
    # the goal: half of the 98 MB one chart took before (49 MB = 46.7 MiB)
    print(f"  {'one chart peak memory (max RSS)':<32} {one_peak:6.1f} MiB  ({one_peak * 1.048576:.0f} MB){'':<47} "
          f"{'<= 46.7 MiB (49 MB)':<28} {'met' if one_peak <= 46.7 else 'MISSED'}")
    if ("gnuplot", "one") in res:
        print(f"  {'(gnuplot one chart peak)':<32} {max(res[('gnuplot', 'one')]['rss']):6.1f} MiB")
    for label, build in (("sweep, bounce/pitch metrics", a.build),
                         ("(before) sweep", a.before)):
        bench_sweep = os.path.join(build, "stage", "bin", "bench_sweep") if build else ""
        if not os.access(bench_sweep, os.X_OK):
            continue
        p = subprocess.run([bench_sweep, "20000"], capture_output=True, text=True, check=True)
        m = re.search(r"([0-9.]+) ms CPU \(([0-9.]+) us per point\)", p.stdout)
        if m:
            rate = 1e6 / float(m.group(2))
            print(f"  {label:<32} {rate:8.0f} points per CPU second "
                  f"({m.group(2)} us a point, 20000 points){'':<8} {'>= 100000 per core':<28} "
                  f"{'met' if rate >= 100000 else 'MISSED'}")
    if a.sweep_map:
        side = max(2, int(round(a.sweep_map ** 0.5)))
        if shutil.which("parallel"):
            cmd = (f"parallel -j2 '{flatride} sweep front.ride_rate=10..60kN/m:{side} "
                   f"rear.ride_rate=10..60kN/m:{side} --metric pitch_freq_hz,bounce_freq_hz "
                   f"--shard {{}}/2 -o {out}/map_{{}}.csv' ::: 1 2")
            t0 = time.monotonic()
            subprocess.run(cmd, shell=True, check=True, stderr=subprocess.DEVNULL)
            wall = time.monotonic() - t0
            print(f"  {'sweep map, GNU Parallel -j2':<32} {wall:8.2f} s for {side * side} points "
                  f"({side * side / wall:.0f} points per second on two cores)")
        else:
            print("  note: GNU Parallel not installed (apt-get install parallel): map skipped")

    print("\n== flatride phase split ==")
    start = med(res, ("flatride", "start"))
    print(f"  process start (exec, ld.so, malloc re-exec; `figure --help`): {1e3 * start:6.1f} ms")
    print(f"  data gain --format csv, whole process:                       {1e3 * med(res, ('flatride', 'data')):6.1f} ms")
    print(f"  one chart, whole process:                                    {1e3 * med(res, ('flatride', 'one')):6.1f} ms")
    stages = {}
    for e in res[("flatride", "report")]["err"]:
        m = re.search(r"ms: (.*)", e)
        if m:
            for part in m.group(1).split(","):
                k, v = part.strip().rsplit(" ", 1)
                stages.setdefault(k, []).append(float(v))
    if stages:
        split = ", ".join(f"{k} {statistics.median(v):.0f}" for k, v in stages.items())
        print(f"  report --stats (median ms; CPU stages overlap on two threads): {split}")
    if os.access(bench_inproc, os.X_OK):
        print("  one figure inside a process (bench_figures, 15 runs):")
        sys.stdout.flush()
        p = subprocess.run([bench_inproc, "15", out], capture_output=True, text=True, check=True)
        for line in p.stdout.splitlines():
            print("    " + line.strip())
    if a.numfmt:
        t = os.path.join(a.build, "stage", "bin", "test_core_numfmt_roundtrip")
        p = subprocess.run([t, str(a.numfmt)], capture_output=True, text=True)
        lines = [l for l in p.stdout.splitlines() if l.startswith("numfmt")]
        print("\n== number formatter ==\n  " + (lines[0] if lines else p.stdout[-300:]))
        if p.returncode != 0:
            print("  FAILED: the formatter differs from its reference")
    shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
