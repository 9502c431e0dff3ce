#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Free-surface elevation at wave gauges from a probes function object.

    waveGauges.py CASE [--name gauges] [--field alpha.water] [--h 2.5]
                       [--omega 3.833] [--window T1 T2] [--pair X1 X2]
                       [--out FILE] [--gauge-file FILE] [--plot PNG]

A gauge is a column of probes at one (x, y), one probe per cell centre, dz
apart (as tutorials/waveFlume/*/system/gauges writes them). Everything below
the lowest probe cell is taken to be water, so

    eta(t) = z_base + dz * sum_k alpha_k(t) - h,   z_base = z_1 - dz/2.

Reads every postProcessing/NAME/<startTime>/FIELD (restarts are joined, later
files win). For each gauge, over the window (default: the last three wave
periods), prints the mean level, the mean crest-to-trough height and the
first-harmonic height 2 sqrt(A^2 + B^2) of eta = A cos wt + B sin wt.
With --pair X1 X2, splits the first harmonic at the two gauges nearest X1, X2
into incident and reflected waves (Goda & Suzuki 1976; linear dispersion for
k) and prints K_r. Summary lines are "key value".
--gauge-file writes eta in the gauge-file format of picinFoam's waveGauges
function object (see waveAnalysis.py), for waveAnalysis.py's stats,
reflection and plots; gauge positions (x, y, h).
"""

import argparse
import math
import os
import re
import sys

import numpy as np

_probe_re = re.compile(r"#\s*Probe\s+(\d+)\s*\(([^)]*)\)")


def read_probes(path):
    """(locations (n,3), times (m,), values (m,n)) of one probes file."""
    locs = {}
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                m = _probe_re.match(line)
                if m:
                    locs[int(m.group(1))] = [float(v) for v in m.group(2).split()]
                continue
            s = line.split()
            if s:
                rows.append([float(v) for v in s])
    n = len(locs)
    loc = np.array([locs[i] for i in range(n)])
    width = 1 + n
    rows = [r for r in rows if len(r) == width]
    data = np.array(rows) if rows else np.zeros((0, width))
    return loc, data[:, 0], data[:, 1:]


def read_case_probes(case, name, field):
    base = os.path.join(case, "postProcessing", name)
    if not os.path.isdir(base):
        raise SystemExit("no %s" % base)
    starts = []
    for d in os.listdir(base):
        try:
            starts.append((float(d), d))
        except ValueError:
            pass
    starts.sort()
    loc, tt, vv = None, [], []
    for t0, d in starts:
        p = os.path.join(base, d, field)
        if not os.path.exists(p):
            continue
        l, t, v = read_probes(p)
        if loc is None:
            loc = l
        elif l.shape != loc.shape or not np.allclose(l, loc):
            raise SystemExit("%s: probe locations differ between restarts" % p)
        # a restart at t0 replaces what was written after t0
        if tt:
            keep = [i for i in range(len(tt)) if tt[i] < t0]
            tt = [tt[i] for i in keep]
            vv = [vv[i] for i in keep]
        tt.extend(t.tolist())
        vv.extend(v.tolist())
    if loc is None:
        raise SystemExit("no %s files under %s" % (field, base))
    return loc, np.array(tt), np.array(vv)


def gauges_from_probes(loc, values, h, up=2):
    """Group probe columns; returns list of (x, eta(t))."""
    horiz = [i for i in range(3) if i != up]
    keys = np.round(loc[:, horiz], 6)
    out = []
    for key in sorted(set(map(tuple, keys))):
        idx = np.where(np.all(keys == np.array(key), axis=1))[0]
        z = loc[idx, up]
        order = np.argsort(z)
        idx, z = idx[order], z[order]
        dz = float(np.median(np.diff(z))) if len(z) > 1 else 0.0
        zbase = z[0] - 0.5 * dz
        eta = zbase + dz * values[:, idx].sum(axis=1) - h
        out.append((key[0], key[1], eta))
    return out


def wavenumber(omega, h, g=9.81):
    k = omega * omega / g
    for _ in range(100):
        k = omega * omega / (g * math.tanh(k * h))
    return k


def harmonic(t, eta, omega):
    """Least-squares eta = c + A cos wt + B sin wt."""
    M = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, A, B = np.linalg.lstsq(M, eta, rcond=None)[0]
    return c, A, B


def crest_trough(t, eta, period):
    """Mean crest-to-trough height over whole periods in the series."""
    hs = []
    t0 = t[0]
    while t0 + period <= t[-1] + 1e-9:
        s = (t >= t0) & (t < t0 + period)
        if np.any(s):
            hs.append(eta[s].max() - eta[s].min())
        t0 += period
    return float(np.mean(hs)) if hs else float("nan")


def goda_suzuki(A1, B1, A2, B2, k, dl):
    s = abs(math.sin(k * dl))
    c, sn = math.cos(k * dl), math.sin(k * dl)
    aI = math.sqrt((A2 - A1 * c - B1 * sn)**2 + (B2 + A1 * sn - B1 * c)**2) / (2 * s)
    aR = math.sqrt((A2 - A1 * c + B1 * sn)**2 + (B2 - A1 * sn - B1 * c)**2) / (2 * s)
    return aI, aR


def main(argv=None):
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--name", default="gauges", help="function object name")
    ap.add_argument("--field", default="alpha.water")
    ap.add_argument("--h", type=float, default=2.5, help="still water depth")
    ap.add_argument("--omega", type=float, default=3.833,
                    help="wave angular frequency [rad/s]")
    ap.add_argument("--window", type=float, nargs=2, metavar=("T1", "T2"))
    ap.add_argument("--pair", type=float, nargs=2, metavar=("X1", "X2"))
    ap.add_argument("--out", help="write t and eta of every gauge")
    ap.add_argument("--gauge-file",
                    help="write eta in the waveGauges format (waveAnalysis.py)")
    ap.add_argument("--plot", nargs="?", const="waveGauges.png")
    args = ap.parse_args(argv)

    loc, t, v = read_case_probes(args.case, args.name, args.field)
    columns = gauges_from_probes(loc, v, args.h)
    gauges = [(x, eta) for x, _, eta in columns]
    period = 2 * math.pi / args.omega
    if args.window:
        t1, t2 = args.window
    else:
        t2 = t[-1]
        t1 = max(t[0], t2 - 3 * period)
    sel = (t >= t1) & (t <= t2)
    print("# case %s, %d gauges, t = %g ... %g s, window %g ... %g s"
          % (os.path.abspath(args.case), len(gauges), t[0], t[-1], t1, t2))
    print("# %8s %10s %10s %10s" % ("x", "mean", "H(c-t)", "H(1st)"))
    fits = {}
    for x, eta in gauges:
        if sel.sum() < 4:
            print("  %8.3f   (too few samples in window)" % x)
            continue
        c, A, B = harmonic(t[sel], eta[sel], args.omega)
        fits[x] = (A, B)
        print("  %8.3f %10.5f %10.5f %10.5f"
              % (x, eta[sel].mean(), crest_trough(t[sel], eta[sel], period),
                 2 * math.hypot(A, B)))
    print("tEnd %.6g" % t[-1])
    for x, eta in gauges:
        if x in fits:
            print("H1_x%g %.5f" % (x, 2 * math.hypot(*fits[x])))
    if args.pair and fits:
        xs = np.array(sorted(fits))
        x1 = xs[np.argmin(np.abs(xs - args.pair[0]))]
        x2 = xs[np.argmin(np.abs(xs - args.pair[1]))]
        k = wavenumber(args.omega, args.h)
        dl = x2 - x1
        aI, aR = goda_suzuki(*fits[x1], *fits[x2], k, dl)
        print("# Goda & Suzuki: gauges %g, %g (dl/L = %.3f)"
              % (x1, x2, dl * k / (2 * math.pi)))
        print("HI %.5f" % (2 * aI))
        print("HR %.5f" % (2 * aR))
        print("Kr %.4f" % (aR / aI if aI > 0 else float("nan")))
    if args.out:
        with open(args.out, "w") as f:
            f.write("# t " + " ".join("eta(x=%g)" % x for x, _ in gauges) + "\n")
            for i in range(len(t)):
                f.write("%.6g " % t[i] + " ".join("%.6g" % e[i] for _, e in gauges)
                        + "\n")
    if args.gauge_file:
        with open(args.gauge_file, "w") as f:
            f.write("# Wave gauges: surface elevation (m) above the still "
                    "water level %.12g\n" % args.h)
            f.write("# Source: waveGauges.py %s (probes %s/%s)\n"
                    % (os.path.abspath(args.case), args.name, args.field))
            for i, (x, y, _) in enumerate(columns):
                f.write("# Gauge %d (%.12g %.12g %.12g)\n" % (i, x, y, args.h))
            f.write("# Time          " + "".join(
                "\tgauge%d" % i for i in range(len(columns))) + "\n")
            for j in range(len(t)):
                f.write("%.10g" % t[j] + "".join(
                    "\t%.10g" % c[2][j] for c in columns) + "\n")
        print("gaugeFile %s" % args.gauge_file)
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(len(gauges), 1, figsize=(10, 1.6 * len(gauges)),
                               sharex=True, squeeze=False)
        for a, (x, eta) in zip(ax[:, 0], gauges):
            a.plot(t, eta, lw=0.8)
            a.set_ylabel("x=%g" % x)
            a.grid(alpha=0.3)
        ax[-1, 0].set_xlabel("t [s]")
        fig.suptitle("free-surface elevation [m]")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print("plot %s" % args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
