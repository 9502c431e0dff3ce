#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Assertions on picinFoam regression runs; prints PASS:/FAIL: lines.

    checks.py hydrostatic CASE
    checks.py damBreak CASE [--reference INTERFOAM_CASE]
    checks.py compareFronts CASE_A CASE_B --tol 0.05 --name NAME
    checks.py restart FULL_CASE RESTARTED_CASE TIME
"""

import argparse
import os
import re
import subprocess
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
from foamCase import FoamCase, read_foam_file  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402


def read_positions(case, tname, cloud="particles"):
    text = read_foam_file(os.path.join(case.path, tname, "lagrangian", cloud, "positions"))
    pts = re.findall(r"\(\s*([-+\d.eE]+)\s+([-+\d.eE]+)\s+([-+\d.eE]+)\s*\)", text)
    return np.array(pts, dtype=float)


def log_particles(path):
    counts = [int(m) for m in re.findall(r"^Particles: (\d+)", open(path).read(), re.M)]
    return counts


def hydrostatic(args):
    case = FoamCase(args.case)
    g = case.read_g()
    gmag = np.linalg.norm(g)
    up = -g / gmag
    t, tname = case.times()[-1]
    C = case.cell_centres
    lo, hi = case.bounds
    h = args.depth
    rho = 1000.0

    steps = len(re.findall(r"^Time = ", open(os.path.join(case.path, "log.picinFoam")).read(), re.M))
    check("hydrostatic.steps", steps >= 2000, "%d time steps (need >= 2000)" % steps)

    U = case.read_field(tname, "U")
    umax = np.abs(U).max()
    lim = 1e-3 * np.sqrt(gmag * h)
    check("hydrostatic.rest", umax < lim,
          "max|U| = %.3g m/s at t = %g (limit 1e-3 sqrt(g h) = %.3g)" % (umax, t, lim))

    # Bottom pressure: the bottom-row cell centres lie dy/2 above the floor;
    # hydrostatics from the surface down to the floor adds rho g dy/2
    p = case.read_field(tname, "p")
    height = C @ up - lo @ up
    dy = 2 * height.min()
    bottom = height < 0.75 * dy
    pFloor = p[bottom].mean() + rho * gmag * 0.5 * dy
    pTheory = rho * gmag * h
    err = abs(pFloor / pTheory - 1)
    check("hydrostatic.bottomPressure", err < 0.01,
          "floor pressure %.1f Pa, rho g h = %.1f Pa, error %.3f%% (limit 1%%)"
          % (pFloor, pTheory, 100 * err))
    spread = (p[bottom].max() - p[bottom].min()) / pTheory
    check("hydrostatic.bottomPressureUniform", spread < 0.01,
          "spread of the bottom-row pressure %.3f%% of rho g h (limit 1%%)" % (100 * spread))

    counts = log_particles(os.path.join(case.path, "log.picinFoam"))
    check("hydrostatic.particleCount", len(counts) > 0 and min(counts) == max(counts),
          "particles min %d max %d over the run" % (min(counts), max(counts)))

    X = read_positions(case, tname)
    top = (X @ up - lo @ up).max()
    check("hydrostatic.noParticleAbove", top <= h + dy,
          "highest particle %.4f m above the floor, surface %.3f m, one cell %.3f m"
          % (top, h, dy))


def front_series(path):
    out = subprocess.run(
        [sys.executable, os.path.join(here, "..", "..", "..", "validation", "scripts", "damBreakFront.py"), path],
        capture_output=True, text=True, check=True).stdout
    summary = dict()
    series = []
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and not line.startswith("#"):
            try:
                summary[parts[0]] = float(parts[1])
            except ValueError:
                pass
        elif len(parts) == 6 and not line.startswith("#"):
            series.append([float(v) for v in parts])
    return summary, np.array(series)


def damBreak(args):
    s, ser = front_series(args.case)
    check("damBreak.frontData", s["rmseZrel"] < args.tolData,
          "surge front RMSE against Martin & Moyce %.3f (%.2f%% of the last point; limit %.1f%%)"
          % (s["rmseZ"], s["rmseZrel"], args.tolData))
    # The column height is measured in whole cells: dy/(n^2 a) = 1/40 at a/20
    check("damBreak.columnData", s["rmseH"] < args.cellH,
          "residual column RMSE %.4f (%.2f%%; limit one cell, %.4f)"
          % (s["rmseH"], s["rmseHrel"], args.cellH))
    check("damBreak.volume", s["maxAbsVolumeDrift"] < 1.0,
          "largest |volume drift| %.3f%% (limit 1%%), at the end %.3f%%"
          % (s["maxAbsVolumeDrift"], s["volumeDrift"]))
    if args.reference:
        compare(args.case, args.reference, 0.05, "damBreak.frontVsInterFoam")


def compare(a, b, tol, name):
    _, sa = front_series(a)
    _, sb = front_series(b)
    # Column 1: t, 2: Z; compare where the front has left the column (Z > 1.2)
    t = sb[:, 0]
    Za = np.interp(t, sa[:, 0], sa[:, 2])
    Zb = sb[:, 2]
    m = (Zb > 1.2) & (t <= min(sa[-1, 0], sb[-1, 0]))
    rel = np.sqrt(np.mean((Za[m] - Zb[m]) ** 2)) / Zb[m].max()
    mx = np.max(np.abs(Za[m] / Zb[m] - 1))
    check(name, rel < tol and m.sum() > 5,
          "RMS front difference %.2f%% of the largest front, largest local %.2f%% over %d times (limit %.0f%%)"
          % (100 * rel, 100 * mx, m.sum(), 100 * tol))


def compareFronts(args):
    compare(args.a, args.b, args.tol, args.name)


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("hydrostatic"); p.add_argument("case"); p.add_argument("--depth", type=float, default=0.5)
    p.set_defaults(func=hydrostatic)
    p = sub.add_parser("damBreak"); p.add_argument("case"); p.add_argument("--reference")
    # Martin & Moyce lag both solvers (gate release): interFoam on the same
    # mesh is 6.2% off; 10% still fails a wrong gravity, density or transfer
    p.add_argument("--tolData", type=float, default=10.0)
    p.add_argument("--cellH", type=float, default=1.0 / 40)
    p.set_defaults(func=damBreak)
    p = sub.add_parser("compareFronts"); p.add_argument("a"); p.add_argument("b")
    p.add_argument("--tol", type=float, default=0.05); p.add_argument("--name", default="fronts")
    p.set_defaults(func=compareFronts)
    args = ap.parse_args()
    try:
        args.func(args)
    except Exception as e:  # a check that cannot run has failed
        check(args.cmd + ".error", False, "%s: %s" % (type(e).__name__, e))
    return 1 if failed() else 0


if __name__ == "__main__":
    sys.exit(main())
