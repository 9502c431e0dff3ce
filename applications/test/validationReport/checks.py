#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The `draws` check of applications/test/validationReport/Alltest:
validation/scripts/report.py on made-up results (two solvers, two
resolutions, picinFoam with two and three draws, interFoam's finer run on
two processes); its `unreached` check: ratios() on two made-up fronts
that do not overlap in error; and its `ledger` check: the report written
again from the ledger alone, then with one run made again.

    checks.py TOP RUNDIR
"""

import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

# The made-up runs: (solver, run directory, wall time s, error %)
RUNS = [
    ("picinFoam", "1", 10.0, 10.0), ("picinFoam", "1.seed1", 14.0, 12.0),
    ("picinFoam", "2", 90.0, 4.0), ("picinFoam", "2.seed1", 100.0, 6.0),
    ("picinFoam", "2.seed2", 110.0, 8.0),
    ("interFoam", "1", 50.0, 9.0), ("interFoam", "2", 1000.0, 3.0),
]
# The run on two processes (the others serial)
PARALLEL = ("interFoam", "2")
# The ratio is printed to 3 digits
RATIO_TOL = 5e-3


def write_case(results):
    case = os.path.join(results, "synthetic")
    os.makedirs(case, exist_ok=True)
    with open(os.path.join(case, "info"), "w") as f:
        f.write("title Synthetic\nmetric made-up error\nmetricUnit %\n"
                "reference data\nsolvers picinFoam interFoam\n"
                "resolutions_picinFoam 1 2\nresolutions_interFoam 1 2\n"
                "label_1 coarse\nlabel_2 fine\n")
    for solver, name, wall, error in RUNS:
        d = os.path.join(case, solver, name)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "result"), "w") as f:
            f.write("wallTime %g\ncpuTime %g\nsteps 100\nsimTime 1\ncells 10\n"
                    "commit abc%s\nfinishedAt 2026-01-01T00:00Z\nerror %g\n"
                    % (wall, 0.9 * wall, len(name), error))
            if (solver, name) == PARALLEL:
                f.write("processes 2\n")


def expected_ratio():
    """interFoam's time over picinFoam's at the geometric middle of the
    errors both reach, on the fronts of the means (log-log interpolation)."""
    def means(solver):
        pts = {}
        for s, name, wall, error in RUNS:
            if s == solver:
                pts.setdefault(name.split(".")[0], []).append((wall, error))
        return sorted((np.mean([p[0] for p in v]), np.mean([p[1] for p in v]))
                      for v in pts.values())
    p, i = means("picinFoam"), means("interFoam")
    e = math.sqrt(max(p[-1][1], i[-1][1]) * min(p[0][1], i[0][1]))

    def time_at(front, e):
        (t0, e0), (t1, e1) = front
        w = (math.log(e0) - math.log(e)) / (math.log(e0) - math.log(e1))
        return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return time_at(i, e) / time_at(p, e)


def check_unreached(top):
    """ratios() names a solver's costlier, less accurate runs when its
    best does not reach the other's error, and says a finer grid would
    tell when it has none"""
    sys.path.insert(0, os.path.join(top, "validation", "scripts"))
    import report
    fp = [(10.0, 5.0, "coarse")]
    fi = [(30.0, 2.0, "coarse")]
    finer = [(10.0, 5.0, "coarse"), (80.0, 6.0, "fine")]
    named = report.ratios(fp, fi, "%", allp=finer, alli=fi)
    bare = report.ratios(fp, fi, "%", allp=fp, alli=fi)
    ok = ("costlier runs are no more accurate (fine, 80 s, 6 %)" in named
          and "a finer grid would tell" not in named
          and "a finer grid would tell" in bare and "costlier" not in bare)
    print("%s: unreached: a solver whose finer run is less accurate is named as not "
          "converging to the other's error; one with no finer run is not"
          % ("PASS" if ok else "FAIL"))
    if not ok:
        print("    with a finer run: %s\n    without: %s" % (named, bare))
    return 0 if ok else 1


def report_rows(text):
    """The lines of a report that are its runs' numbers: the table's rows,
    the ratios, the figures (not the machine, the date, the commit)."""
    return [l for l in text.splitlines() if l.startswith("| synthetic")
            or "At equal" in l or l.startswith("![")]


def run_report(top, results, out, figures, ledger):
    r = subprocess.run(["/usr/bin/python3", os.path.join(top, "validation", "scripts",
                                                         "report.py"),
                        "--mode", "full", "--results", results, "--out", out,
                        "--figures", figures, "--ledger", ledger],
                       capture_output=True, text=True)
    return open(out).read() if r.returncode == 0 else "report.py failed: " + r.stderr[-300:]


def check_ledger(top, run):
    """A fresh clone's report: the ledger written with the report of the
    runs gives the same table, ratios and figures when no run is there
    (the time series picinFoam's finer run owns included); a run made
    again there replaces its point, the others stay the ledger's"""
    base = os.path.join(run, "ledger")
    results, fresh = os.path.join(base, "results"), os.path.join(base, "fresh")
    figures, ledger = os.path.join(base, "figures"), os.path.join(base, "full.jsonl")
    write_case(results)
    # a time-series picture of picinFoam's finer run (report.py copies it)
    fine = os.path.join(results, "synthetic", "picinFoam", "2")
    with open(os.path.join(fine, "result"), "a") as f:
        f.write("plot eta.png\n")
    with open(os.path.join(fine, "eta.png"), "wb") as f:
        f.write(b"made-up picture")
    first = run_report(top, results, os.path.join(base, "R1.md"), figures, ledger)
    os.makedirs(os.path.join(fresh, "synthetic"))
    shutil.copy(os.path.join(results, "synthetic", "info"), os.path.join(fresh, "synthetic"))
    again = run_report(top, fresh, os.path.join(base, "R2.md"), figures, ledger)
    problems = []
    if report_rows(first) != report_rows(again) or len(report_rows(first)) < 5:
        problems.append("from the ledger alone: %s" % "; ".join(
            set(report_rows(again)) ^ set(report_rows(first))) or again[:300])
    if "synthetic-picinFoam-series.png" not in again:
        problems.append("the series figure the ledger's point owns is not shown")
    # interFoam's finer run made again, error 2 (was 3)
    d = os.path.join(fresh, "synthetic", "interFoam", "2")
    os.makedirs(d)
    with open(os.path.join(d, "result"), "w") as f:
        f.write("wallTime 1000\ncpuTime 900\nsteps 100\nsimTime 1\ncells 10\n"
                "error 2\n")
    rerun = run_report(top, fresh, os.path.join(base, "R3.md"), figures, ledger)
    rows = {tuple(c.strip() for c in l.split("|")[2:4]): l.split("|")[10].strip()
            for l in report_rows(rerun) if l.startswith("| synthetic")}
    want = {("picinFoam", "coarse"): "11 ± 1.4 (2)", ("picinFoam", "fine"): "6 ± 2 (3)",
            ("interFoam", "coarse"): "9", ("interFoam", "fine"): "2"}
    if rows != want:
        problems.append("with interFoam's finer run made again: errors %s, expected %s"
                        % (rows, want))
    # the report says how many of its points are the ledger's: all four
    # from the ledger alone, three once a run is made again
    for text, n in ((again, 4), (rerun, 3)):
        if "%d of these points are" % n not in text:
            problems.append("the report does not say %d of its points are the "
                            "ledger's" % n)
    lines = [json.loads(l) for l in open(ledger)]
    if sorted((x["solver"], x["res"], x["error"]) for x in lines) != sorted(
            [("interFoam", "1", "9"), ("interFoam", "2", "2"),
             ("picinFoam", "1", "11"), ("picinFoam", "2", "6")]):
        problems.append("ledger afterwards: %s" % [(x["solver"], x["res"], x["error"])
                                                  for x in lines])
    print("%s: ledger: %s" % ("FAIL" if problems else "PASS", "; ".join(problems) or
          "the report from the ledger alone has the runs' table, ratios and "
          "figures (%d lines the same); a run made again replaces its point "
          "(interFoam fine 3 -> 2 %%), the other three stay, and the report "
          "counts the ledger's points (4, then 3)" % len(report_rows(first))))
    return 1 if problems else 0


def main(top, run):
    results = os.path.join(run, "results")
    write_case(results)
    out = os.path.join(run, "REPORT.md")
    r = subprocess.run(["/usr/bin/python3", os.path.join(top, "validation", "scripts",
                                                         "report.py"),
                        "--mode", "full", "--results", results, "--out", out,
                        "--figures", os.path.join(run, "figures")],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print("FAIL: draws: report.py failed: %s" % r.stderr.strip()[-300:])
        return 1
    text = open(out).read()
    rc = 0
    rows = {}
    for line in text.splitlines():
        c = [x.strip() for x in line.split("|")]
        if len(c) > 10 and c[1] == "synthetic":
            rows[(c[2], c[3])] = c
    # mean, sample sd and count; the wall time the mean
    want = {("picinFoam", "coarse"): ("11 ± 1.4 (2)", "12.0"),
            ("picinFoam", "fine"): ("6 ± 2 (3)", "100.0"),
            ("interFoam", "coarse"): ("9", "50.0"),
            ("interFoam", "fine"): ("3", "1000.0")}
    for k, (err, wall) in want.items():
        got = rows.get(k)
        if not got or got[10] != err or got[7] != wall:
            print("FAIL: draws: %s %s: error '%s', wall '%s'; expected '%s', '%s'"
                  % (k[0], k[1], got[10] if got else "no row", got[7] if got else "",
                     err, wall))
            rc = 1
    m = re.search(r"(\d+) runs, each on one core but synthetic interFoam fine "
                  r"on 2 processes: (\d+) s wall", text)
    total = sum(x[2] for x in RUNS)
    if not m or int(m.group(1)) != len(RUNS) or abs(int(m.group(2)) - total) > 0.5:
        print("FAIL: draws: totals '%s', expected %d runs, %.0f s"
              % (m.group(0) if m else "none", len(RUNS), total))
        rc = 1
    m = re.search(r"At equal error picinFoam is ([0-9.]+) times faster", text)
    ratio = expected_ratio()
    if not m or abs(float(m.group(1)) / ratio - 1) > RATIO_TOL:
        print("FAIL: draws: equal-error ratio %s, expected %.4g"
              % (m.group(1) if m else "none", ratio))
        rc = 1
    if "mean minus and plus one standard deviation" not in text:
        print("FAIL: draws: no ratio at the mean -/+ one standard deviation")
        rc = 1
    if rc == 0:
        print("PASS: draws: means, sample sd and counts of 2 and 3 draws, %d runs "
              "%.0f s in all (the one on 2 processes named), equal-error ratio %s "
              "(expected %.4g)"
              % (len(RUNS), total, m.group(1), ratio))
    return rc | check_unreached(top) | check_ledger(top, run)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
