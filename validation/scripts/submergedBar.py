#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Beji & Battjes (1993) submerged bar, case A: picinFoam (and its
interFoam twin) against the measured surface elevation at gauges 4-11.

    submergedBar.py [--pic CASE] [--inter CASE] [--series FILE --series-name NAME]
                    [--data DIR | --reference FILE [--reference-name NAME]] [--plot PNG]
                    [--wall-pic S] [--wall-inter S]

--series adds another model's run: a text file whose columns are the time
(s) and the surface elevation (m) at gauges 4-11 ('#' lines are comments),
as validation/submergedBar/Allbasilisk writes Basilisk's. --reference
compares the runs with such a series instead of the measured data: the
reference's series over the data's window, 33-39 s of its own time.

For each solver and gauge: the RMSE of the surface elevation over the
measured window (t = 33-39 s) as a fraction of H = 0.02 m, and the
amplitudes of the first three harmonics (least-squares fit at w, 2w, 3w
over the same window) against those of the data, and their L2 error over
all gauges (harmonic_error). The experiment's time
origin is not the paddle start: each solver's series is shifted in time by
the one lag (within half a period) that best aligns its gauge 4 with the
measured gauge 4, as is customary (e.g. Basilisk's bar test); the lag is
printed. So is each gauge's own best lag against it (the phase error
gathered on the way) and the RMSE at that lag: the error of the wave's
shape, its timing taken out.
Then the RMSE with the one shift that fits all gauges best (common_lag):
the same unknown time origin, estimated from gauges 4-11 instead of gauge 4
alone, so that a phase error gathered over the bar is shared out instead of
falling on the gauges furthest from gauge 4.

The interFoam twin's gauges are the water volume V of one column of cells
right of each gauge x (system/gauges): eta = (V - V0)/(dx dy), V0 the
column's still water at the first step written (the waves reach gauge 1
seconds later), dx the column's width (system/blockMeshDict's cells) and dy
the mesh's thickness; the still water's V0 takes out the difference
between the column's staircase bed and the bar (up to half a cell).
"""

import argparse
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from waveAnalysis import read_gauges  # noqa: E402

H = 0.02
T = 2.02
OMEGA = 2 * np.pi / T
DEPTH = 0.4
GAUGE_X = [2.0, 4.0, 5.2, 10.5, 12.5, 13.5, 14.5, 15.7, 17.3, 19.0, 21.0]
MEASURED = range(4, 12)           # gauges with data (1-based)
DATA_WINDOW = (33.0, 39.0)        # the measured series' span (s)
THICKNESS = 0.02                  # interFoam mesh thickness (m)


def read_data(folder):
    out = {}
    for n in MEASURED:
        d = np.loadtxt(os.path.join(folder, "gauge-%d.dat" % n))
        out[n] = (d[:, 0], d[:, 1] / 100.0)
    return out


def read_pic(case):
    t, eta, _, meta = read_gauges(os.path.join(case, "postProcessing", "gauges"),
                               return_meta=True)
    return t, {n: eta[:, n - 1] for n in range(1, 12)}


def column_width(case):
    """The interFoam twin's cell width: its one block's x extent over nx."""
    import re
    s = open(os.path.join(case, "system", "blockMeshDict")).read()
    s = re.sub(r"//.*", "", s)
    verts = re.search(r"vertices\s*\((.*?)\n\s*\);", s, re.S).group(1)
    xs = [float(v.split()[0]) for v in re.findall(r"\(([^()]*)\)", verts)]
    nx = int(re.search(r"hex\s*\([^)]*\)\s*\(\s*(\d+)", s).group(1))
    return (max(xs) - min(xs)) / nx


def read_series(path):
    """Another model's gauges 4-11: time and elevation columns."""
    d = np.loadtxt(path, comments="#")
    if d.ndim != 2 or d.shape[1] != 1 + len(MEASURED):
        raise ValueError("%s: %d columns, expected the time and gauges 4-11 (%d)"
                         % (path, d.shape[1] if d.ndim == 2 else 1, 1 + len(MEASURED)))
    t = d[:, 0]
    return t, {n: d[:, j + 1] for j, n in enumerate(MEASURED)}


def reference_as_data(path):
    """A model's series as the data: its samples within the data's window."""
    t, series = read_series(path)
    m = (t >= DATA_WINDOW[0]) & (t <= DATA_WINDOW[1])
    return {n: (t[m], series[n][m]) for n in MEASURED}


def read_inter(case):
    series = {}
    t = None
    width = column_width(case)
    for n in range(1, 12):
        base = os.path.join(case, "postProcessing", "gauge%d" % n)
        rows = []
        for tdir in sorted(os.listdir(base), key=float):
            path = os.path.join(base, tdir, "volFieldValue.dat")
            rows.append(np.loadtxt(path, comments="#"))
        d = np.vstack(rows)
        d = d[np.unique(d[:, 0], return_index=True)[1]]
        eta = (d[:, 1] - d[0, 1]) / (width * THICKNESS)
        if t is None:
            t = d[:, 0]
        series[n] = np.interp(t, d[:, 0], eta)
    return t, series


def harmonics(t, eta, nharm=3):
    cols = [np.ones_like(t)]
    for k in range(1, nharm + 1):
        cols += [np.cos(k * OMEGA * t), np.sin(k * OMEGA * t)]
    c, *_ = np.linalg.lstsq(np.array(cols).T, eta, rcond=None)
    return [np.hypot(c[2 * k - 1], c[2 * k]) for k in range(1, nharm + 1)]


def rmse_at(t, eta, td, ed, lag):
    """The RMSE (m) of the series eta(t), shifted by lag, at the data's
    times td against the data's elevations ed"""
    return np.sqrt(np.mean((np.interp(td + lag, t, eta) - ed) ** 2))


def best_lag(t, eta, td, ed):
    """The lag (within half a period) that best aligns eta with the data,
    and the RMSE there"""
    lags = np.linspace(-T / 2, T / 2, 2021)
    err = [rmse_at(t, eta, td, ed, s) for s in lags]
    i = int(np.argmin(err))
    return lags[i], err[i]


def compare(name, t, series, data):
    td4, ed4 = data[4]
    lag, _ = best_lag(t, series[4], td4, ed4)
    rows = []
    for n in MEASURED:
        td, ed = data[n]
        num = np.interp(td + lag, t, series[n])
        rmse = rmse_at(t, series[n], td, ed, lag) / H
        hd = harmonics(td, ed)
        hn = harmonics(td, num)
        # this gauge's own best lag, against gauge 4's: the phase error
        # gathered on the way (positive: the numerical wave arrives late),
        # and the RMSE at it: what is left is the wave's shape (heights and
        # harmonics), not its timing
        own, shape = best_lag(t, series[n], td, ed)
        rows.append((n, rmse, hn, hd, own - lag, shape / H))
    return lag, rows


# The one time shift fitted to all gauges is searched this far (s) either
# side of gauge 4's: the waves' lags over the bar are below 0.15 s
COMMON_LAG_RANGE = 0.3


def common_lag(t, series, data, lag4):
    """The one time shift that gives the least RMSE averaged over gauges
    4-11 (the experiment's unknown time origin fitted to all gauges, as
    Basilisk's bar test does by eye with its t0 = -0.24 s, instead of to
    gauge 4 alone), and each gauge's RMSE / H at it."""
    def rmse(lag):
        return np.array([rmse_at(t, series[n], *data[n], lag) / H for n in MEASURED])
    lags = lag4 + np.linspace(-COMMON_LAG_RANGE, COMMON_LAG_RANGE, 601)
    means = [rmse(s).mean() for s in lags]
    best = lags[int(np.argmin(means))]
    return best, rmse(best)


def harmonic_error(rows):
    """The first three harmonic amplitudes at gauges 4-11 against the
    data's: |A - A_data| / |A_data| over all of them (L2 norms), and the
    same for each harmonic apart. Unlike the RMSE of the series it does not
    count a phase error, so a wave of the right height a little late
    scores well and a wave that has lost its harmonics badly."""
    hn = np.array([r[2] for r in rows])
    hd = np.array([r[3] for r in rows])
    total = np.sqrt(((hn - hd) ** 2).sum() / (hd ** 2).sum())
    each = np.sqrt(((hn - hd) ** 2).sum(axis=0) / (hd ** 2).sum(axis=0))
    return total, each


def report(name, lag, rows, wall, against="the data"):
    print("# %s: time lag %.3f s (aligns gauge 4)%s" % (
        name, lag, "" if wall is None else "; wall time %.0f s" % wall))
    print("# gauge  x(m)  RMSE/H   A1/A1data A2/A2data A3/A3data   A1data A2data A3data (m)"
          "   lag vs gauge 4 (s)   RMSE/H at that lag")
    for n, rmse, hn, hd, own, shape in rows:
        print("%s %2d %5.1f  %6.3f   %8.3f %9.3f %9.3f   %.4f %.4f %.4f   %+.3f   %6.3f" % (
            name, n, GAUGE_X[n - 1], rmse, hn[0] / hd[0], hn[1] / hd[1], hn[2] / hd[2],
            hd[0], hd[1], hd[2], own, shape))
    r = np.array([x[1] for x in rows[:5]])
    rs = np.array([x[5] for x in rows[:5]])
    a1 = np.array([x[2][0] / x[3][0] for x in rows])
    total, each = harmonic_error(rows)
    print("%s summary against %s: RMSE/H at gauges 4-8 max %.3f (target 0.15; %.3f "
          "with each gauge's own lag); first harmonic within %.1f%% at every gauge "
          "(target 10%%); harmonics 1-3 at gauges 4-11 %.1f%% off (%s)"
          % (name, against, r.max(), rs.max(), 100 * np.abs(a1 - 1).max(), 100 * total,
             ", ".join("%.1f" % (100 * e) for e in each)))


def plot(path, data, runs, data_name="Beji & Battjes (1993)"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 2, figsize=(11, 10), sharex=True)
    for ax, n in zip(axes.T.flat, MEASURED):
        td, ed = data[n]
        ax.plot(td, 100 * ed, "ko", ms=3, label=data_name)
        for (name, t, series, lag), style in zip(runs, ("C0-", "C3--", "C2-.")):
            m = (t >= td[0] + lag - 0.5) & (t <= td[-1] + lag + 0.5)
            ax.plot(t[m] - lag, 100 * series[n][m], style, lw=1.2, label=name)
        ax.set_title("gauge %d, x = %.1f m" % (n, GAUGE_X[n - 1]), fontsize=9)
        ax.set_ylabel("eta (cm)")
        ax.set_xlim(td[0], td[-1])
    axes[-1, 0].set_xlabel("t (s)")
    axes[-1, 1].set_xlabel("t (s)")
    axes[0, 0].legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pic")
    ap.add_argument("--inter")
    ap.add_argument("--series")
    ap.add_argument("--series-name", default="model")
    ap.add_argument("--data", default=os.path.join(here, "..", "..", "..", "shared", "cases",
                                                   "data", "beji-battjes"))
    ap.add_argument("--reference")
    ap.add_argument("--reference-name", help="the reference's name (default: its file's)")
    ap.add_argument("--plot")
    ap.add_argument("--wall-pic", type=float)
    ap.add_argument("--wall-inter", type=float)
    a = ap.parse_args()
    if not (a.pic or a.inter or a.series):
        ap.error("give at least one of --pic, --inter, --series")

    data = reference_as_data(a.reference) if a.reference else read_data(a.data)
    runs = []
    for name, path, reader, wall in (("picinFoam", a.pic, read_pic, a.wall_pic),
                                     ("interFoam", a.inter, read_inter, a.wall_inter),
                                     (a.series_name, a.series, read_series, None)):
        if not path:
            continue
        t, s = reader(path)
        lag, rows = compare(name, t, s, data)
        against = ((a.reference_name or os.path.basename(a.reference)) if a.reference
                   else "the data")
        report(name, lag, rows, wall, against)
        common, r = common_lag(t, s, data, lag)
        print("%s with one time shift fitted to all gauges (%+.3f s from gauge 4's): "
              "RMSE/H at gauges 4-11 %s; max at 4-8 %.3f, mean %.3f"
              % (name, common - lag, " ".join("%.3f" % x for x in r), r[:5].max(), r.mean()))
        runs.append((name, t, s, lag))
    if a.plot:
        plot(a.plot, data, runs,
             (a.reference_name or os.path.basename(a.reference)) if a.reference
             else "Beji & Battjes (1993)")


if __name__ == "__main__":
    main()
