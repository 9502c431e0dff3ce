#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Ohyama, Kioka & Tada (1995) submerged bar, cases 2, 4, 6: picinFoam and
its interFoam twin at stations 3 and 5 (tutorials/ohyamaBar).

    ohyamaBar.py {--pic CASE | --inter CASE} [{--pic | --inter} CASE]
                 [--periods N] [--plot PNG]

One or two runs, in the order given (two interFoam runs, or two picinFoam
runs, are allowed: a run against a finer one). Each case's
system/caseParameters (read with foamDictionary -expand) give the case,
H0, T0, the cell size and the stations' x. Over the window of
the last N wave periods (default 4) both runs reached, for each station
and solver: the mean crest-to-trough height and the first three harmonic
amplitudes (least-squares fit at w, 2w, 3w, w = 2 pi/T0), all over H0;
with two runs, the RMSE of the first's elevation against the second's over
the window as a fraction of H0, their first harmonic ratio (first over
second) and the time lag (within half a period) that would align them
still (positive: the first run's wave arrives late). The first run is
shifted in time by the lag of its first harmonic at the gauge nearest the
paddle (x = 5 m; align_lag, --no-align: none): picinFoam's paddle and
interFoam's inlet condition start the waves at phases about T0/4 apart. Each run's solver CPU and
wall time come from the last ExecutionTime/ClockTime of its log.
Summary lines are "key value".

picinFoam's gauges: postProcessing/gauges (waveGauges). interFoam's: the
water volume of the column of cells of cell zone gaugeN (system/gauges),
eta = (V - V(0))/(dx dy); the zones are at the x of picinFoam's gauges in
the order of tutorials/ohyamaBar/picinFoam/system/controlDict (GAUGE_X
below).
"""

import argparse
import os
import re
import subprocess
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from waveAnalysis import read_gauges  # noqa: E402

STATIONS = (("station 3", "xStation3"), ("station 5", "xStation5"))
# The seed's Fig. 3 puts PICIN against the experiment at these stations


def parameters(case):
    """The expanded top-level entries of CASE/system/caseParameters."""
    path = os.path.join(case, "system", "caseParameters")
    try:
        text = subprocess.run(["foamDictionary", "-expand", path], check=True,
                              capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit("ohyamaBar.py: cannot expand %s with foamDictionary (source "
                 "etc/bashrc first): %s" % (path, e))
    out = {}
    for m in re.finditer(r"^(\w+)\s+([-+0-9.eE]+);", text, re.M):
        out[m.group(1)] = float(m.group(2))
    return out


def gauge_x(p):
    """The gauges' x, in the order of the tutorials' gauge lists."""
    h0 = p["h0"]
    return [5.0, p["xToe"] - 3 * h0, p["xToe"], p["xCrest0"], p["xBar"],
            p["xStation3b"], p["xStation3"], p["xLee"], p["xStation5"],
            p["xStation5"] + 5.8 * h0]


def read_pic(case, p):
    t, eta, pos = read_gauges(os.path.join(case, "postProcessing", "gauges"))
    return t, {round(x, 6): eta[:, i] for i, x in enumerate(pos[:, 0])}


def read_inter(case, p):
    series, t = {}, None
    for n, x in enumerate(gauge_x(p)):
        base = os.path.join(case, "postProcessing", "gauge%d" % n)
        rows = [np.loadtxt(os.path.join(base, d, "volFieldValue.dat"), ndmin=2)
                for d in sorted(os.listdir(base), key=float)]
        d = np.vstack(rows)
        d = d[np.unique(d[:, 0], return_index=True)[1]]
        eta = (d[:, 1] - d[0, 1]) / (p["dx"] * p["dx"])
        if t is None:
            t = d[:, 0]
        series[round(x, 6)] = np.interp(t, d[:, 0], eta)
    return t, series


def harmonics(t, eta, omega, nharm=3):
    cols = [np.ones_like(t)]
    for k in range(1, nharm + 1):
        cols += [np.cos(k * omega * t), np.sin(k * omega * t)]
    c, *_ = np.linalg.lstsq(np.array(cols).T, eta, rcond=None)
    return [np.hypot(c[2 * k - 1], c[2 * k]) for k in range(1, nharm + 1)]


def wave_height(t, eta, T):
    """Mean over the window's whole periods of max - min per period."""
    n = int((t[-1] - t[0]) / T + 1e-9)
    hs = [np.ptp(eta[(t >= t[0] + i * T) & (t < t[0] + (i + 1) * T)])
          for i in range(n)]
    return float(np.mean(hs)) if hs else float("nan")


def phase_lag(t, a, b, omega):
    """The time by which a's first harmonic follows b's (within half a
    period; positive: a is late)."""
    M = np.array([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)]).T
    (_, ca, sa), (_, cb, sb) = (np.linalg.lstsq(M, e, rcond=None)[0] for e in (a, b))
    d = np.arctan2(sa, ca) - np.arctan2(sb, cb)
    return ((d + np.pi) % (2 * np.pi) - np.pi) / omega


def best_lag(t, a, b, T):
    """The shift s (|s| <= T/2) minimising the RMSE of a(t + s) - b(t)."""
    lags = np.linspace(-T / 2, T / 2, 1001)
    inner = t[(t >= t[0] + T / 2) & (t <= t[-1] - T / 2)]
    err = [np.sqrt(np.mean((np.interp(inner + s, t, a) - np.interp(inner, t, b)) ** 2))
           for s in lags]
    return lags[int(np.argmin(err))]


def run_times(case, solver):
    """(CPU s, wall s) of the solver's last log line with both."""
    cpu = wall = float("nan")
    path = os.path.join(case, "log." + solver)
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                m = re.match(r"ExecutionTime = ([0-9.e+]+) s\s+ClockTime = ([0-9.e+]+) s", line)
                if m:
                    cpu, wall = float(m.group(1)), float(m.group(2))
    return cpu, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pic", dest="runs", action="append",
                    type=lambda c: ("picinFoam", c), help="a picinFoam case")
    ap.add_argument("--inter", dest="runs", action="append",
                    type=lambda c: ("interFoam", c), help="an interFoam case")
    ap.add_argument("--periods", type=float, default=4)
    ap.add_argument("--plot")
    ap.add_argument("--no-align", dest="align", action="store_false",
                    help="no time shift of the first run")
    a = ap.parse_args()
    if not a.runs or len(a.runs) > 2:
        ap.error("give one or two runs (--pic CASE, --inter CASE)")

    runs = []
    for solver, case in a.runs:
        p = parameters(case)
        t, s = (read_pic if solver == "picinFoam" else read_inter)(case, p)
        name = solver if all(r["name"] != solver for r in runs) else solver + "_2"
        runs.append({"name": name, "solver": solver, "case": case, "p": p,
                     "t": t, "s": s})
    p = runs[0]["p"]
    H0, T0 = p["H0"], p["T0"]
    omega = 2 * np.pi / T0
    t_end = min(r["t"][-1] for r in runs)
    t0 = t_end - a.periods * T0
    grid = np.linspace(t0, t_end, int(a.periods * 200) + 1)

    print("case %d" % p["case"])
    print("T0 %.4f" % T0)
    print("H0 %.4f" % H0)
    print("window %.3f %.3f" % (t0, t_end))
    for r in runs:
        cpu, wall = run_times(r["case"], r["solver"])
        print("%s_dx %g" % (r["name"], r["p"]["dx"]))
        print("%s_dz %.6g" % (r["name"], r["p"]["dz"]))
        print("%s_cpu %.1f" % (r["name"], cpu))
        print("%s_wall %.1f" % (r["name"], wall))
        print("%s_simTime %.3f" % (r["name"], r["t"][-1]))
    # The paddle (picinFoam) and the inlet condition (interFoam) start their
    # waves at different phases (picinFoam's about T0/4 later, measured at
    # x = 5 m): the first run is shifted by the lag of its first harmonic
    # behind the second's at the gauge nearest the paddle, so that the
    # stations compare what the bar does (the seed aligns at station 3)
    shift = 0.0
    if len(runs) == 2 and a.align:
        x0 = round(gauge_x(p)[0], 6)
        e1, e2 = (np.interp(grid, r["t"], r["s"][x0]) for r in runs)
        shift = phase_lag(grid, e1, e2, omega)
        print("align_lag %.4f" % shift)
        grid1 = grid + shift
        if grid1[-1] > runs[0]["t"][-1]:
            grid = grid - (grid1[-1] - runs[0]["t"][-1])
    for label, key in STATIONS:
        tag = label.replace(" ", "")
        on_grid = []
        for i, r in enumerate(runs):
            eta = np.interp(grid + (shift if i == 0 else 0.0), r["t"],
                            r["s"][round(r["p"][key], 6)])
            on_grid.append(eta)
            A = harmonics(grid, eta, omega)
            print("%s_%s_H %.4f" % (r["name"], tag, wave_height(grid, eta, T0) / H0))
            for k in range(3):
                print("%s_%s_A%d %.4f" % (r["name"], tag, k + 1, A[k] / H0))
        if len(runs) == 2:
            e1, e2 = on_grid
            rmse = np.sqrt(np.mean((e1 - e2) ** 2)) / H0
            ratio = harmonics(grid, e1, omega)[0] / harmonics(grid, e2, omega)[0]
            print("%s_rmse %.4f" % (tag, rmse))
            print("%s_A1ratio %.4f" % (tag, ratio))
            print("%s_lag %.4f" % (tag, best_lag(grid, e1, e2, T0)))
    if a.plot:
        plot(a.plot, runs, t_end, shift)


def plot(path, runs, t_end, shift=0.0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    p = runs[0]["p"]
    H0, T0 = p["H0"], p["T0"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for ax, (label, key) in zip(axes, STATIONS):
        for i, (r, style) in enumerate(zip(runs, ("C0-", "C3--"))):
            s = shift if i == 0 else 0.0
            t, eta = r["t"] - s, r["s"][round(r["p"][key], 6)]
            m = t >= t_end - 8 * T0
            ax.plot(t[m] / T0, eta[m] / H0, style, lw=1.2,
                    label="%s, dx = %g m, dz = %.4g m%s" % (
                        r["solver"], r["p"]["dx"], r["p"]["dz"],
                        ", shifted by %.3f s" % -s if s else ""))
        ax.set_title("%s, x = %.2f m" % (label, p[key]), fontsize=10)
        ax.set_ylabel("eta / H0")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t / T0")
    axes[0].legend(fontsize=9, loc="upper right")
    fig.suptitle("Ohyama et al. (1995) case %d: H0 = %.3f m, T0 = %.3f s, h0 = %.2f m"
                 % (p["case"], H0, T0, p["h0"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
