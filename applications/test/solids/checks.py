#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Assertions on the solids tests; prints PASS:/FAIL: lines.

    checks.py fractions NAME LOG --tol T [--volume V]
    checks.py stillWater NAME CASE --depth H --polygons "x y, ...; x y, ..." [--limit F]
    checks.py refused NAME CASE PHRASE [PHRASE ...]
"""

import argparse
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
from foamCase import FoamCase, read_foam_file  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402


def keys(path):
    out = {}
    for line in open(path):
        parts = line.split()
        if len(parts) == 2:
            try:
                out[parts[0]] = float(parts[1])
            except ValueError:
                pass
    return out


def fractions(a):
    k = keys(a.log)
    if "cellDiff" not in k:
        check(a.name, False, "no comparison in %s" % a.log)
        return
    ok = k["cellDiff"] <= a.tol and k["faceDiff"] <= a.tol
    check(a.name, ok, "largest difference of cell fractions %.3g, face fractions %.3g "
          "(limit %g; %d and %d cut cells)" % (k["cellDiff"], k["faceDiff"], a.tol,
                                              k["nCutA"], k["nCutB"]))
    if a.volume is not None:
        # Cut cells with less than 1% fluid are made solid
        # (solidGeometry::minFluidFraction): the volume may exceed the
        # polygons' by at most 1% of a cell per cut cell
        gain = k["solidVolumeA"] - a.volume
        bound = (k["nCutA"] + k["nSliverA"]) * 0.01 * a.cell_volume
        check(a.name + "Volume", -1e-12 * a.volume <= gain <= bound,
              "solid volume from the fractions %.12g m3, exact %.12g, larger by %.3g m3 "
              "(%d slivers made solid; limit 1%% of a cell per cut cell, %.3g m3)"
              % (k["solidVolumeA"], a.volume, gain, k["nSliverA"], bound))


def polygons(text):
    return [np.array([[float(v) for v in p.split()] for p in poly.split(",")])
            for poly in text.split(";")]


def inside(poly, X):
    """Even-odd test of points X (n x 2) against polygon poly (m x 2)."""
    x, y = X[:, 0], X[:, 1]
    res = np.zeros(len(X), dtype=bool)
    m = len(poly)
    for i in range(m):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % m]
        crosses = (y0 > y) != (y1 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
        res ^= crosses & (x < xc)
    return res


def read_positions(case, tname, cloud="particles"):
    text = read_foam_file(os.path.join(case.path, tname, "lagrangian", cloud, "positions"))
    pts = re.findall(r"\(\s*([-+\d.eE]+)\s+([-+\d.eE]+)\s+([-+\d.eE]+)\s*\)", text)
    return np.array(pts, dtype=float)


def stillWater(a):
    case = FoamCase(a.case)
    g = case.read_g()
    gmag = np.linalg.norm(g)
    t, tname = case.times()[-1]
    log = open(os.path.join(case.path, "log.picinFoam")).read()
    rho = 1000.0
    h = a.depth

    steps = len(re.findall(r"^Time = ", log, re.M))
    check(a.name + ".steps", steps >= 2000, "%d time steps (need >= 2000)" % steps)

    # Cut cells make no spurious currents: the largest speed in the water
    # over the written times
    umax, tmax = 0.0, 0.0
    for tw, tn in case.times(include_zero=False):
        U = case.read_field(tn, "U")
        alpha = case.read_field(tn, "alpha.water")
        frac = case.read_field(tn, "fluidFraction")
        wet = (alpha > 0.5) & (frac > 0)
        u = np.linalg.norm(U[wet], axis=1).max()
        if u > umax:
            umax, tmax = u, tw
    lim = a.limit * np.sqrt(gmag * h)
    check(a.name + ".rest", umax < lim,
          "max|U| = %.3g m/s = %.2g sqrt(g h) in the water, at t = %g (limit %g sqrt(g h) = %.3g)"
          % (umax, umax / np.sqrt(gmag * h), tmax, a.limit, lim))
    frac = case.read_field(tname, "fluidFraction")

    # Pressure in the cut cells under water against hydrostatics
    p = case.read_field(tname, "p")
    C = case.cell_centres
    y = C[:, 1]
    cut = (frac > 0) & (frac < 1) & (y < h - 0.05)
    pTheory = rho * gmag * (h - y[cut])
    err = np.abs(p[cut] - pTheory).max() / (rho * gmag * h)
    check(a.name + ".cutCellPressure", cut.sum() > 0 and err < 0.01,
          "largest |p - rho g (h - y)| in %d submerged cut cells %.3f%% of rho g h (limit 1%%)"
          % (cut.sum(), 100 * err))

    counts = [int(m) for m in re.findall(r"^Particles: (\d+)", log, re.M)]
    check(a.name + ".particleCount", len(counts) > 0 and min(counts) == max(counts),
          "particles min %d max %d over the run" % (min(counts), max(counts)))

    X = read_positions(case, tname)[:, :2]
    nIn = sum(int(inside(poly, X).sum()) for poly in polygons(a.polygons))
    check(a.name + ".noParticleInSolid", nIn == 0,
          "%d of %d particles inside a solid at t = %g" % (nIn, len(X), t))

    # The gauges read the surface height over the solids: still water
    # stands at the level it was set to, to a tenth of a cell (the gauges
    # integrate the water of the column: the bar's 0.0637 m, three cells,
    # missing from their reading was the error this catches)
    gauges = np.loadtxt(os.path.join(case.path, "postProcessing", "gauges", "0",
                                     "surfaceElevation.dat"))
    dz = np.diff(np.unique(np.round(C[:, 1], 9))).min()
    worst = np.abs(gauges[:, 1:]).max(axis=0)
    check(a.name + ".gaugeLevel", worst.max() < 0.1 * dz,
          "largest |eta| at the gauges (flat bed, slope, crest) %s m (limit a tenth of a cell, %.3g m)"
          % (" ".join("%.2g" % w for w in worst), 0.1 * dz))

    moved = [int(m) for m in re.findall(r"moved out of solids: (\d+)", log)]
    print("INFO: %s particles moved out of solids in %d of %d steps, %d in all"
          % (a.name, len(moved), steps, sum(moved)))


def standingWave(a):
    """Period and decay of the standing wave of cases/shallowWave: the mean of
    the two end gauges (antinodes, in phase) fitted by a cosine of the
    frequency that fits best (least squares over 0.8-1.2 times linear
    theory's); its amplitude over the first and the last period"""
    d = np.loadtxt(os.path.join(a.case, "postProcessing", "gauges", "0",
                                "surfaceElevation.dat"))
    t = d[:, 0]
    e = 0.5 * (d[:, 1] + d[:, 3])
    level = e.mean()
    e = e - level
    g, k = 9.81, 2 * np.pi / a.length
    w0 = np.sqrt(g * k * np.tanh(k * a.depth))

    def fit(w, m):
        A = np.c_[np.cos(w * t[m]), np.sin(w * t[m]), np.ones(m.sum())]
        r, res = np.linalg.lstsq(A, e[m], rcond=None)[:2]
        return np.hypot(r[0], r[1]), (res[0] if len(res) else 0.0)

    allT = np.ones_like(t, dtype=bool)
    ws = np.linspace(0.8 * w0, 1.2 * w0, 4001)
    w = ws[np.argmin([fit(wi, allT)[1] for wi in ws])]
    T, T0 = 2 * np.pi / w, 2 * np.pi / w0
    first = fit(w, t < T)[0]
    last = fit(w, t > t[-1] - T)[0]
    check(a.name + ".period", abs(T / T0 - 1) < a.period_tol,
          "period %.4f s, linear theory at h = %g m %.4f s (%+.2f%%, limit %g%%)"
          % (T, a.depth, T0, 100 * (T / T0 - 1), 100 * a.period_tol))
    check(a.name + ".decay", last / first >= a.keep,
          "amplitude over the last of %.0f periods %.3f of the first's (limit %g)"
          % ((t[-1] - t[0]) / T, last / first, a.keep))
    # The level: over the cut bed the level set's volume is 0.17-0.30%
    # above its start (the log), 0.17-0.3 mm of the 0.1 m: a fifth of a
    # cell; the gauge errors this catches are the solid's height (0.1 m)
    # or its cut row (0.005 m)
    dz = a.cell
    check(a.name + ".level", abs(level) < 0.2 * dz,
          "mean elevation at the end gauges %.2g m (limit a fifth of a cell, %g m)" % (level, 0.2 * dz))


def refused(a):
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    from refusal import refused as refusedLog
    check(a.name, *refusedLog(a.case, a.phrases))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("fractions"); p.add_argument("name"); p.add_argument("log")
    p.add_argument("--tol", type=float, required=True); p.add_argument("--volume", type=float)
    p.add_argument("--cell-volume", dest="cell_volume", type=float, default=8e-6)
    p = sub.add_parser("stillWater"); p.add_argument("name"); p.add_argument("case")
    p.add_argument("--depth", type=float, required=True); p.add_argument("--polygons", required=True)
    p.add_argument("--limit", type=float, default=1e-3)
    p = sub.add_parser("standingWave"); p.add_argument("name"); p.add_argument("case")
    p.add_argument("--depth", type=float, required=True); p.add_argument("--length", type=float, required=True)
    p.add_argument("--cell", type=float, required=True)
    p.add_argument("--period-tol", dest="period_tol", type=float, default=0.01)
    p.add_argument("--keep", type=float, default=0.7)
    p = sub.add_parser("refused"); p.add_argument("name"); p.add_argument("case")
    p.add_argument("phrases", nargs="+")
    a = ap.parse_args()
    {"fractions": fractions, "stillWater": stillWater, "standingWave": standingWave,
     "refused": refused}[a.cmd](a)
    sys.exit(1 if failed() else 0)


if __name__ == "__main__":
    main()
