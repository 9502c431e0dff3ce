#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""validation/REPORT.md from the runs of validation/Allrun.

    report.py --mode quick|full --results DIR [--cases "a b"] --out REPORT.md
              --figures DIR [--ledger FILE] [--previous FILE]

DIR/<case>/info (written by validation/Allrun from the case file: title,
metric, metricUnit, reference, details, note, extraMetrics, solvers,
resolutions_<solver>, label_<res>)
and DIR/<case>/<solver>/<res>/result (key value lines: wallTime, cpuTime,
steps, simTime, cells, particles, error or value, the case's own keys,
`plot NAME` for a time-series figure in the run directory). Further draws
of a run with another random seed (validation/Allrun -seeds N) are
DIR/<case>/<solver>/<res>.seed<n>/: a point of the report is then the mean
of its draws (error, value, every numeric key; times too), the table gives
the error's sample standard deviation and the number of draws, and the
Pareto figure the spread as an error bar.

Writes:
  - one table of every run: case, solver, resolution, cells, particles,
    simulated time, wall and CPU time, steps, error (and the case's
    `details` keys);
  - per case a Pareto figure <figures>/<case>-pareto.png: error against wall
    time, log axes, a point per resolution, both solvers;
  - per case the ratio at equal error (wall time of interFoam over that of
    picinFoam) and at equal wall time (error of interFoam over picinFoam),
    interpolated in log space on each solver's Pareto front (the runs no
    other run of the same solver beats in both time and error); where the
    fronts do not overlap, it says so and compares the nearest ends;
  - the time-series figure of each solver's finest run, copied to
    <figures>/<case>-<solver>-series.png, and its ParaView snapshot
    (snapshot.png in the run, validation/scripts/snapshot) to
    <figures>/<case>-<solver>-snapshot.png;
  - what makes the runs reproducible: OpenFOAM version, compiler and flags
    (wmake -show-cxx, -show-cxxflags), CPU model and cores, git commit, date;
  - the section "## Previous measurements" of the report it replaces (or
    --previous FILE), unchanged, at the end.

The ledger (--ledger FILE, JSON lines; validation/ledger/<mode>.jsonl,
committed with the report): every point of the report, one line each, as
the table shows it but to six digits (case, solver, res, draws, the means
and their _sd, the figure it owns: seriesFigure, snapshotFigure). A point
no run under DIR gives is taken from it, so the report of a fresh clone
(whose DIR is empty) is the committed one, and a run made there joins the
others; a point DIR gives replaces the ledger's. report.py writes the
ledger anew with the points of its report (the lines of cases it does not
report kept as they are).

reference "finest SOLVER" in a case's info: the runs give a `value`; the
error is |value - v_ref| / |v_ref| in %, v_ref that of SOLVER's finest
resolution (the last in the list), which is then the reference point and
left out of the Pareto fronts.
"""

import argparse
import datetime
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

# Figure size (inches) and resolution: about 30-40 KB per Pareto PNG,
# readable on a page of the report
PARETO_SIZE = (5.0, 3.6)
PARETO_DPI = 90
# The heading of the hand-kept section at the end of the report: carried
# over from the report being replaced
PREVIOUS = "## Previous measurements"
# Keys of a run's result that are names, not measurements (never averaged
# over draws, even where they read as a number)
TEXT_KEYS = {"commit", "finishedAt", "lastFinishedAt", "plot"}
COLOURS = {"picinFoam": "tab:blue", "interFoam": "tab:orange"}
MARKERS = {"picinFoam": "o", "interFoam": "s"}


def read_kv(path):
    out = {}
    if not os.path.isfile(path):
        return out
    with open(path) as f:
        for line in f:
            s = line.rstrip("\n").split(None, 1)
            if s:
                out[s[0]] = s[1] if len(s) > 1 else ""
    return out


def num(d, key):
    try:
        return float(d[key])
    except (KeyError, ValueError):
        return float("nan")


def load_case(results, name, ledger=None):
    """The case's info and its runs: the draws under results, else the
    ledger's point (ledger: {(case, solver, res): point})."""
    ledger = ledger or {}
    info = read_kv(os.path.join(results, name, "info"))
    if not info:
        return None
    info["name"] = name
    solvers = info.get("solvers", "").split()
    resolutions = {s: info.get("resolutions_" + s, info.get("resolutions", "")).split()
                   for s in solvers}
    draws = {(s, r): xs for s in solvers for r in resolutions[s]
             for xs in [read_draws(results, name, s, r)] if xs}
    ref = info.get("reference", "data").split()
    if len(ref) == 2 and ref[0] == "finest" and resolutions.get(ref[1]):
        finest_errors(draws, ledger, name, (ref[1], resolutions[ref[1]][-1]))
    runs = []
    for s in solvers:
        for r in resolutions[s]:
            label = info.get("label_" + r, r)
            if (s, r) in draws:
                runs.append(mean_draws(draws[(s, r)], label))
            elif (name, s, r) in ledger:
                runs.append(dict(ledger[(name, s, r)], label=label))
    info["solverList"] = solvers
    info["resList"] = []
    for s in solvers:
        info["resList"] += [r for r in resolutions[s] if r not in info["resList"]]
    info["runs"] = runs
    return info


def read_draws(results, name, s, r):
    """The results of the draws of solver s at resolution r: the run
    itself first, then <res>.seed<n> in the order of n."""
    top = os.path.join(results, name, s)
    if not os.path.isdir(top):
        return []
    names = [r] + sorted((d for d in os.listdir(top)
                          if re.fullmatch(re.escape(r) + r"\.seed[0-9]+", d)),
                         key=lambda d: int(d.rsplit("seed", 1)[1]))
    out = []
    for n in names:
        d = os.path.join(top, n)
        res = read_kv(os.path.join(d, "result"))
        if res:
            res.update(solver=s, res=r, dir=d)
            out.append(res)
    return out


def finest_errors(draws, ledger, name, key):
    """reference "finest SOLVER": each draw's error from its `value`
    against the mean value of the finest run key = (solver, res), from its
    draws or else from the ledger's point; the ledger's points keep theirs
    (they were made against the same reference unless it ran again)."""
    finest = draws.get(key, [])
    if finest:
        vref = np.mean([num(x, "value") for x in finest])
    else:
        vref = num(ledger.get((name,) + key, {}), "value")
    for (s, r), xs in draws.items():
        for x in xs:
            v = num(x, "value")
            x["error"] = "%.6g" % (100 * abs(v - vref) / abs(vref)) \
                if np.isfinite(vref) and vref != 0 else "nan"
            x["isReference"] = bool(finest) and xs is finest
    if (name,) + key in ledger and not finest:
        ledger[(name,) + key]["isReference"] = True


def read_ledger(path):
    """{(case, solver, res): point} from a ledger file (none: {})."""
    out = {}
    if path and os.path.isfile(path):
        with open(path) as f:
            for line in f:
                if line.strip():
                    x = json.loads(line)
                    out[(x["case"], x["solver"], x["res"])] = dict(x, fromLedger=True)
    return out


# A point's keys that are the report's own, not the run's (never in the ledger)
NOT_LEDGER = {"dir", "label", "fromLedger", "isReference"}


def finished(points):
    """When and at which commits the points' runs ended: the span ("A", or
    "A to B"; "" where none is recorded) and the commits, sorted (a point of
    several draws has its first and last end and its draws' commits joined
    by commas)."""
    stamps = sorted(x[k] for x in points for k in ("finishedAt", "lastFinishedAt")
                    if x.get(k))
    commits = sorted(set(c for x in points if x.get("commit")
                         for c in str(x["commit"]).split(",")))
    span = "" if not stamps else stamps[0] if stamps[0] == stamps[-1] \
        else "%s to %s" % (stamps[0], stamps[-1])
    return span, commits


def ledger_origins(points):
    """Where the ledger's points come from, one clause a source: "; N of
    them: <carriedFrom>" for the points a report carried over, and "; N of
    them runs of their own, finished <dates> at commits <commits>" for those
    their runs recorded; the counts only where there is more than one
    source."""
    groups = {}
    for x in points:
        groups.setdefault(x.get("carriedFrom"), []).append(x)
    own = groups.pop(None, [])
    many = len(groups) + bool(own) > 1
    out = ["; %s%s" % ("%d of them: " % len(g) if many else "", c)
           for c, g in sorted(groups.items())]
    if own:
        span, commits = finished(own)
        out.append("; %s%s%s" % (
            ("%d of them " % len(own) if many else "")
            + ("a run of its own" if len(own) == 1 else "runs of their own"),
            ", finished %s" % span if span else "",
            " at commit%s %s" % ("s" if len(commits) > 1 else "", ", ".join(commits))
            if commits else ""))
    return "".join(out)


def write_ledger(path, cases, ledger):
    """The ledger anew: the points of cases, then the old lines of cases
    not reported (in the order they had)."""
    names = {c["name"] for c in cases}
    lines = []
    for c in cases:
        for x in c["runs"]:
            y = {k: v for k, v in x.items() if k not in NOT_LEDGER}
            y["case"] = c["name"]
            lines.append(json.dumps(y, sort_keys=True))
    lines += [json.dumps({k: v for k, v in x.items() if k not in NOT_LEDGER},
                         sort_keys=True)
              for key, x in ledger.items() if key[0] not in names]
    with open(path, "w") as f:
        f.write("".join(l + "\n" for l in lines))


def mean_draws(xs, label):
    """One run from the draws xs (dicts of one solver and resolution): the
    first draw's text keys (its dir and plot), `draws` (their number), and
    for several the mean of every key all draws give as a number, with its
    sample standard deviation as <key>_sd."""
    out = dict(xs[0], label=label, draws=len(xs))
    if len(xs) == 1:
        return out
    for k in xs[0]:
        if k in TEXT_KEYS or not isinstance(xs[0][k], str):
            continue
        v = np.array([num(x, k) for x in xs])
        if np.all(np.isfinite(v)):
            out[k] = "%.6g" % v.mean()
            out[k + "_sd"] = "%.6g" % v.std(ddof=1)
    # the first and the last draw's end, every draw's commit
    stamps = sorted(x["finishedAt"] for x in xs if "finishedAt" in x)
    if stamps:
        out["finishedAt"], out["lastFinishedAt"] = stamps[0], stamps[-1]
    out["commit"] = ",".join(sorted(set(x["commit"] for x in xs if "commit" in x)))
    return out


def front(points):
    """Pareto front of (time, error) points: sorted by time, each point
    more accurate than every cheaper one."""
    pts = sorted((t, e, lab) for t, e, lab in points
                 if t > 0 and e > 0 and np.isfinite(t) and np.isfinite(e))
    out = []
    for p in pts:
        if not out or p[1] < out[-1][1]:
            out.append(p)
    return out


def interp_log(xs, ys, x):
    """Piecewise-linear interpolation in log-log space; xs increasing."""
    return math.exp(np.interp(math.log(x), np.log(xs), np.log(ys)))


def span(v):
    return "%.3g" % v.min() if v.min() == v.max() else "%.3g-%.3g" % (v.min(), v.max())


def run_text(p, unit):
    return "%s, %.0f s, %.3g %s" % (p[2], p[0], p[1], unit)


def ratios(fp, fi, unit, time="wall time", brief=False, allp=(), alli=()):
    """Text for picinFoam's front fp against interFoam's fi (lists of
    (time, error, label), time increasing, error decreasing). brief: the
    headline numbers only. allp, alli: all runs of each solver, the front's
    and the others (costlier and less accurate), named when the less
    accurate solver's costlier runs are no closer to the other's error."""
    if len(fp) == 0 or len(fi) == 0:
        return "One of the solvers has no run with a finite error: no ratio."
    lines, short = [], []
    tp, ep = np.array([p[0] for p in fp]), np.array([p[1] for p in fp])
    ti, ei = np.array([p[0] for p in fi]), np.array([p[1] for p in fi])
    # equal error: time as a function of error (error decreasing on a front)
    lo, hi = max(ep.min(), ei.min()), min(ep.max(), ei.max())
    if lo <= hi:
        levels = [lo, math.sqrt(lo * hi), hi] if hi > lo else [lo]
        parts = ["%.2f at error %.3g %s" % (time_ratio(fp, fi, e), e, unit)
                 for e in levels]
        mid = fmt_ratio(parts[len(parts) // 2])
        lines.append("**At equal error picinFoam is %s times faster than interFoam** "
                     "(interFoam's %s over picinFoam's, interpolated on the two "
                     "Pareto fronts in log space over the errors both reach: %s)."
                     % (mid, time, "; ".join(parts)))
        short.append("at equal error picinFoam is %s times faster" % mid)
    else:
        # the more accurate solver's cheapest front run that beats the
        # other's most accurate run
        if ei.min() < ep.min():
            best, other, bname, oname = fp[-1], [p for p in fi if p[1] < ep.min()][0], \
                "picinFoam", "interFoam"
            costlier = [p for p in allp if p[0] > best[0] and p[1] > 0]
        else:
            best, other, bname, oname = fi[-1], [p for p in fp if p[1] < ei.min()][0], \
                "interFoam", "picinFoam"
            costlier = [p for p in alli if p[0] > best[0] and p[1] > 0]
        r = other[0] / best[0]
        if costlier:
            unreached = ("; %s's costlier runs are no more accurate (%s): on these "
                         "grids its error does not fall towards %s's with resolution, "
                         "so a finer grid is not expected to reach it" % (
                             bname, "; ".join(run_text(p, unit) for p in sorted(costlier)),
                             oname))
        else:
            unreached = ("; %s does not reach that error on these grids (a finer "
                         "grid would tell what it costs)" % bname)
        lines.append("**The Pareto fronts do not overlap in error** (picinFoam %s, "
                     "interFoam %s %s): no equal-error ratio. %s's most accurate run "
                     "(%s) is beaten by %s's cheapest run that does better (%s), "
                     "which takes %.3g times its %s for %.2f times its error%s."
                     % (span(ep), span(ei), unit, bname, run_text(best, unit), oname,
                        run_text(other, unit), r, time, other[1] / best[1],
                        "; so at equal error %s is at least %.3g times faster than %s"
                        % (oname, 1 / r, bname) if r < 1 else unreached))
        short.append("no overlap in error: %s beats %s's best error %s"
                     % (oname, bname, "with %.3g times the %s" % (r, time)))
    lo, hi = max(tp.min(), ti.min()), min(tp.max(), ti.max())
    if lo <= hi:
        levels = [lo, math.sqrt(lo * hi), hi] if hi > lo else [lo]
        parts = []
        for t in levels:
            r = interp_log(ti, ei, t) / interp_log(tp, ep, t)
            parts.append("%.2f at %.3g s" % (r, t))
        mid = fmt_ratio(parts[len(parts) // 2])
        lines.append("**At equal %s picinFoam is %s times more accurate** "
                     "(interFoam's error over picinFoam's: %s)."
                     % (time, mid, "; ".join(parts)))
        short.append("at equal %s picinFoam is %s times more accurate" % (time, mid))
    else:
        lines.append("The fronts do not overlap in %s either (picinFoam %s s, "
                     "interFoam %s s): no equal-time ratio." % (
                         time, span(tp), span(ti)))
        short.append("no overlap in %s" % time)
    return "; ".join(short) + "." if brief else " ".join(lines)


def fmt_ratio(part):
    return part.split()[0]


def metrics(case):
    """(key, name, unit) of the case's metric ("error") and its extras."""
    out = [("error", case.get("metric", "error"), case.get("metricUnit", ""))]
    for k in case.get("extraMetrics", "").split():
        out.append((k, case.get("metricName_" + k, k), case.get("metricUnit_" + k, "")))
    return out


def points(case, solver, key, time="wallTime", shift=0):
    """(time, metric, label) of a solver's runs; shift: the metric moved by
    that many of its standard deviations over the draws (0 where none)."""
    def value(x):
        sd = num(x, key + "_sd")
        return num(x, key) + (shift * sd if np.isfinite(sd) else 0)
    return [(num(x, time), value(x), x["label"]) for x in case["runs"]
            if x["solver"] == solver and not x.get("isReference")]


def time_ratio(fp, fi, e):
    """interFoam's time over picinFoam's at error e, each interpolated on
    its front (lists of (time, error, label), error decreasing) in log space."""
    def time_at(f):
        return interp_log([p[1] for p in f][::-1], [p[0] for p in f][::-1], e)
    return time_at(fi) / time_at(fp)


def equal_error_ratio(fp, fi):
    """time_ratio at the geometric middle of the errors both fronts reach
    (None where they do not overlap)."""
    if not fp or not fi:
        return None
    lo = max(min(p[1] for p in fp), min(p[1] for p in fi))
    hi = min(max(p[1] for p in fp), max(p[1] for p in fi))
    return time_ratio(fp, fi, math.sqrt(lo * hi)) if lo <= hi else None


def spread_text(case, key):
    """How the equal-error ratio moves with picinFoam's errors at their mean
    minus and plus one standard deviation of the draws ("" without draws,
    or where neither overlaps interFoam's front)."""
    if not any(np.isfinite(num(x, key + "_sd")) for x in case["runs"]
               if x["solver"] == "picinFoam"):
        return ""
    fi = front(points(case, "interFoam", key))
    r = [equal_error_ratio(front(points(case, "picinFoam", key, shift=k)), fi)
         for k in (-1, 1)]
    if not any(r):
        return ""   # no overlap either way: the text above says what there is
    return ("With picinFoam's errors at their mean minus and plus one standard "
            "deviation of its draws, the equal-error ratio is %s and %s." % tuple(
                "%.3g" % v if v else "none (no overlap)" for v in r))


def plain_log_ticks(ax):
    """Log axes (after plotting) labelled in plain numbers (240, not
    2.4 x 10^2): the decades and, between them, the ticks at 2, 3, 4, 5, 7 of
    each decade on an axis of less than a decade, 2 and 5 on one of up to
    two decades, none on a longer one (their labels would run together)"""
    from matplotlib.ticker import FuncFormatter

    def minor_formatter(leads):
        def f(v, _):
            lead = v / 10 ** math.floor(math.log10(v)) if v > 0 else 0
            return "%g" % v if any(abs(lead - d) < 1e-6 for d in leads) else ""
        return FuncFormatter(f)
    for axis, lim in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        decades = math.log10(max(lim) / min(lim)) if min(lim) > 0 else 0
        leads = (2, 3, 4, 5, 7) if decades < 1 else (2, 5) if decades <= 2 else ()
        axis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
        axis.set_minor_formatter(minor_formatter(leads))


def pareto_plot(case, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ms = metrics(case)
    fig, axes = plt.subplots(1, len(ms), figsize=(PARETO_SIZE[0] * len(ms), PARETO_SIZE[1]),
                             squeeze=False)
    for ax, (key, name, unit) in zip(axes[0], ms):
        for s in case["solverList"]:
            pts = [p for p in points(case, s, key)
                   if p[0] > 0 and p[1] > 0 and np.isfinite(p[1])]
            if not pts:
                continue
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-" + MARKERS.get(s, "^"),
                    color=COLOURS.get(s), label=s)
            # the spread of the draws (the error's sample standard deviation;
            # on log axes the lower bar stops at a tenth of the mean)
            sd = {x["label"]: num(x, key + "_sd") for x in case["runs"]
                  if x["solver"] == s}
            bars = [(t, e, sd[lab]) for t, e, lab in pts
                    if np.isfinite(sd.get(lab, float("nan")))]
            if bars:
                ax.errorbar([b[0] for b in bars], [b[1] for b in bars],
                            yerr=[[min(b[2], 0.9 * b[1]) for b in bars],
                                  [b[2] for b in bars]],
                            fmt="none", ecolor=COLOURS.get(s), capsize=3)
            ranks = {x["label"]: ", %d ranks" % num(x, "processes") for x in case["runs"]
                     if x["solver"] == s and num(x, "processes") > 1}
            for t, e, lab in pts:
                ax.annotate(lab + ranks.get(lab, ""), (t, e), textcoords="offset points",
                            xytext=(4, 4),
                            fontsize=7, color=COLOURS.get(s))
        ax.set_xscale("log")
        ax.set_yscale("log")
        plain_log_ticks(ax)
        ax.set_xlabel("wall time (s; serial unless marked with its ranks)")
        ax.set_ylabel("%s (%s)" % ("error" if key == "error" else key, unit))
        ax.set_title(name if len(name) < 60 else name[:57] + "...", fontsize=8)
        ax.grid(which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(case.get("title", case["name"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=PARETO_DPI)
    plt.close(fig)


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True,
                              timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def reproducibility(top):
    cpu = ""
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    mem = sh("awk '/MemTotal/ {printf \"%.1f GiB\", $2/1048576}' /proc/meminfo")
    commit = sh("git -C '%s' rev-parse --short HEAD" % top)
    # changes other than the report's own files (its ledger too)
    dirty = sh("git -C '%s' status --porcelain --untracked-files=no -- . "
               "':!validation/REPORT.md' ':!validation/figures' ':!validation/ledger'" % top)
    return [
        "| | |", "|---|---|",
        "| OpenFOAM | %s (%s), %s |" % (os.environ.get("WM_PROJECT_VERSION", "?"),
                                       sh("dpkg-query -W -f='${Version}' openfoam")
                                       or "Debian package", os.environ.get("WM_OPTIONS", "")),
        "| compiler | %s |" % sh("$(wmake -show-cxx) --version | head -1"),
        "| flags | `%s` |" % sh("wmake -show-cxxflags"),
        "| machine | %s, %s cores (nproc), %s |" % (cpu, os.cpu_count(), mem),
        "| git commit | %s%s |" % (commit, " (with local changes)" if dirty else ""),
        "| report written | %s |" % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
    ]


def recorded(n, total):
    """" (the n points that record it)" where fewer than all do"""
    if n >= total:
        return ""
    return " (the point that records it)" if n == 1 else " (the %d points that record it)" % n


def fmt(v, spec="%.3g"):
    return spec % v if np.isfinite(v) else "-"


def with_sd(x, key, spec="%.4g", sd=True):
    """A result's value as the table shows it: as written for one draw, the
    mean (and its sample standard deviation: sd) for several."""
    if key + "_sd" not in x:
        return x.get(key, "-")
    m, d = num(x, key), num(x, key + "_sd")
    # draws that print the same value differ by round-off only
    return spec % m + ((" ± %.2g" % d if d > 1e-9 * abs(m) else " ± 0") if sd else "")


def error_text(x):
    """The table's error: the value, or for several draws their mean, sample
    standard deviation and number ("6.9 ± 1.3 (9)")."""
    if "error_sd" not in x:
        return fmt(num(x, "error"), "%.3g")
    return "%s ± %s (%d)" % (fmt(num(x, "error"), "%.3g"),
                             fmt(num(x, "error_sd"), "%.2g"), x["draws"])


def figure_run(case, solver, kind, figures):
    """The run whose figure of this kind ("series": the time series against
    the reference, its `plot`; "snapshot": the ParaView picture) the report
    shows: the finest run that has one, its picture copied to
    figures/<case>-<solver>-<kind>.png (a run under the results: from its
    directory; a point of the ledger: the figure it owns, already there).
    The run gets the figure's name as <kind>Figure; None where no run has
    a picture."""
    name, key = "%s-%s-%s.png" % (case["name"], solver, kind), kind + "Figure"
    runs = [x for x in case["runs"] if x["solver"] == solver]
    shown = None
    for x in reversed(runs):
        if "dir" in x:
            src = os.path.join(x["dir"], x.get("plot", "") if kind == "series"
                               else "snapshot.png")
            if os.path.isfile(src) and (kind != "series" or "plot" in x):
                shutil.copyfile(src, os.path.join(figures, name))
                shown = x
                break
        elif x.get(key) == name and os.path.isfile(os.path.join(figures, name)):
            shown = x
            break
    for x in runs:
        x.pop(key, None)
    if shown:
        shown[key] = name
    return shown


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--mode", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--cases", default="")
    ap.add_argument("--out", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--ledger", help="the report's points, JSON lines: read "
                    "for the points no run under --results gives, then written "
                    "anew")
    ap.add_argument("--previous", help="markdown appended as is (earlier "
                    "measurements the runs do not reproduce; default: the "
                    "section '%s' of the existing report, kept)" % PREVIOUS)
    a = ap.parse_args(argv)

    top = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    names = a.cases.split() or sorted(
        d for d in os.listdir(a.results)
        if os.path.isfile(os.path.join(a.results, d, "info")))
    ledger = read_ledger(a.ledger)
    cases = [c for c in (load_case(a.results, n, ledger) for n in names) if c]
    os.makedirs(a.figures, exist_ok=True)
    rel = os.path.relpath(a.figures, os.path.dirname(os.path.abspath(a.out)))

    out = ["# Validation report", "",
           "Written by `validation/Allrun -%s` (validation/scripts/report.py) "
           "from the runs under validation/results/%s/. Each case runs "
           "picinFoam and its interFoam twin at the resolutions listed, "
           "each run serially (one process, one core) unless its row gives "
           "`processes`, on a machine shared "
           "with other work (other runs among it): wall times are whole runs (meshing, set-up and "
           "solver); the CPU time (user + system of the run's processes) is "
           "less sensitive to the load." % (a.mode, a.mode), ""]
    runs = [x for c in cases for x in c["runs"]]
    parallel = ["%s %s %s on %d processes" % (c["name"], x["solver"], x["label"], num(x, "processes"))
                for c in cases for x in c["runs"] if num(x, "processes") > 1]
    span, commits = finished(runs)
    n_stamped = sum(1 for x in runs if "finishedAt" in x)
    out += ["Mode **%s**%s.%s" % (
        a.mode, " (coarse resolutions, short times: a check in minutes, "
        "not the converged answer; `validation/Allrun -full` for that)"
        if a.mode == "quick" else "",
        " Runs finished %s, at commit %s%s." % (
            span, ", ".join(commits) or "unrecorded", recorded(n_stamped, len(runs)))
        if span else ""), ""]
    if any(x.get("fromLedger") for x in runs):
        out += ["%d of these points are validation/ledger/%s.jsonl's, no run under "
                "validation/results/%s/ giving them (their runs made on an earlier "
                "machine, or removed since)%s." % (
                    sum(1 for x in runs if x.get("fromLedger")), a.mode, a.mode,
                    ledger_origins([x for x in runs if x.get("fromLedger")])), ""]
    out += ["## What the runs were made with", ""] + reproducibility(top) + [""]

    # a point of several draws stands for that many runs of its mean times
    total_wall = sum(num(x, "wallTime") * x["draws"] for c in cases for x in c["runs"]
                     if np.isfinite(num(x, "wallTime")))
    total_cpu = sum(num(x, "cpuTime") * x["draws"] for c in cases for x in c["runs"]
                    if np.isfinite(num(x, "cpuTime")))
    n_runs = sum(x["draws"] for x in runs)
    drawn = sorted(set("%s %s" % (c["name"], x["solver"]) for c in cases
                       for x in c["runs"] if x["draws"] > 1))
    loads = [num(x, "loadAverage") for x in runs if np.isfinite(num(x, "loadAverage"))]
    out += ["## All runs", "",
            "%d runs, %s: %.0f s wall (%.1f min), %.0f s CPU "
            "(%.1f min) in all%s." % (
                n_runs, "each on one core but " + ", ".join(parallel)
                if parallel else "each on one core",
                total_wall, total_wall / 60, total_cpu, total_cpu / 60,
                "; the machine's load average (1 min) at the runs' ends%s %.1f-%.1f on "
                "%d cores: the other work on it stretches the wall times"
                % (recorded(len(loads), len(runs)),
                   min(loads), max(loads), os.cpu_count()) if loads else ""), ""]
    if drawn:
        out += ["A picinFoam run is one draw of its particles' random jitter "
                "(`seed` in constant/picinProperties). Where a row gives "
                "\"mean ± sd (n)\", it is n runs with seeds 1234 (the "
                "tutorial's), 1, ..., n-1 (`validation/Allrun -seeds n`): its "
                "error, times and other numbers are the means of the draws, sd "
                "their sample standard deviation (the Pareto figures' error "
                "bars), and the ratios use the means (%s)." % ", ".join(drawn), ""]
    out += ["| case | solver | resolution | cells | particles | simulated (s) "
            "| wall (s) | CPU (s) | steps | error | unit | details |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        # the case's own keys, then its extra metrics (every number a
        # ratio below is made of is in the table)
        details = c.get("details", "").split()
        details += [k for k, _, _ in metrics(c)[1:] if k not in details]
        for x in c["runs"]:
            det = ", ".join("%s %s" % (k, with_sd(x, k)) for k in details if k in x)
            if x.get("isReference"):
                det = ("reference; " + det) if det else "reference"
            out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c["name"], x["solver"], x["label"], x.get("cells", "-"),
                fmt(num(x, "particles"), "%.0f"), x.get("simTime", "-"),
                fmt(num(x, "wallTime"), "%.1f"), fmt(num(x, "cpuTime"), "%.1f"),
                with_sd(x, "steps", "%.0f", False), error_text(x), c.get("metricUnit", ""), det))
    out.append("")

    for c in cases:
        out += ["## %s" % c.get("title", c["name"]), "",
                "Case file validation/cases/%s. Resolutions: %s." % (c["name"], ", ".join(
                    c.get("label_" + r, r) for r in c["resList"])), ""]
        for key, name, unit in metrics(c):
            fronts = {sv: front(points(c, sv, key)) for sv in c["solverList"]}
            if "picinFoam" in fronts and "interFoam" in fronts:
                out += ["%s: %s (%s)." % ("Metric" if key == "error" else "Also `%s`" % key,
                                           name, unit),
                        "", " ".join(t for t in (
                            ratios(fronts["picinFoam"], fronts["interFoam"], unit,
                                   allp=points(c, "picinFoam", key),
                                   alli=points(c, "interFoam", key)),
                            spread_text(c, key)) if t), ""]
                cpu = {sv: front(points(c, sv, key, "cpuTime")) for sv in c["solverList"]}
                if all(cpu[sv] for sv in ("picinFoam", "interFoam")):
                    out += ["With the CPU time (user + system, less sensitive to "
                            "the machine's other load) for the wall time: "
                            + ratios(cpu["picinFoam"], cpu["interFoam"], unit,
                                     "CPU time", brief=True), ""]
        if c.get("note"):
            out += [c["note"], ""]
        fig = os.path.join(a.figures, "%s-pareto.png" % c["name"])
        if any(p[0] > 0 and p[1] > 0 and np.isfinite(p[1]) for key, _, _ in metrics(c)
               for sv in c["solverList"] for p in points(c, sv, key)):
            pareto_plot(c, fig)
            out += ["![%s: error against wall time](%s/%s)" % (
                c["name"], rel, os.path.basename(fig)), ""]
        else:
            out += ["No run with a finite error yet: no Pareto figure.", ""]
        for kind in ("series", "snapshot"):
            for s in c["solverList"]:
                alt = "against the reference" if kind == "series" else \
                    "alpha.water%s (ParaView)" % (
                        ", the particles by |U|" if s == "picinFoam" else "")
                x = figure_run(c, s, kind, a.figures)
                if x:
                    out += ["![%s %s %s%s %s](%s/%s)" % (
                        c["name"], s, x["label"], ":" if kind == "snapshot" else "",
                        alt, rel, x[kind + "Figure"]), ""]

    sizes = sorted(os.path.getsize(os.path.join(a.figures, f))
                   for f in os.listdir(a.figures) if f.endswith(".png"))
    out += ["Figures: %d PNG files under validation/figures/, %.0f KB in all."
            % (len(sizes), sum(sizes) / 1024.0), ""]
    previous = ""
    if a.previous:
        previous = open(a.previous).read()
    elif os.path.isfile(a.out):
        m = re.search("^" + re.escape(PREVIOUS), open(a.out).read(), re.M)
        previous = m.string[m.start():] if m else ""
    if previous:
        out += [previous.rstrip(), ""]
    with open(a.out, "w") as f:
        f.write("\n".join(out))
    if a.ledger:
        write_ledger(a.ledger, cases, ledger)
    print("report.py: wrote %s and %d figures under %s"
          % (a.out, len(sizes), a.figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
