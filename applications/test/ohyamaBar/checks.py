#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Assertions on the ohyamaBar tests; prints PASS:/FAIL: lines.

    checks.py stillWater NAME CASE
    checks.py staircase NAME INTERCASE PICCASE
"""

import argparse
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
sys.path.insert(0, os.path.join(here, "..", "solids"))
from foamCase import FoamCase  # noqa: E402
from ohyamaBar import gauge_x, parameters  # noqa: E402
from checks import inside, read_positions  # noqa: E402  (solids' checks)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402

G = 9.81
RHO = 1000.0
# Still water over cut cells: the limit of applications/test/solids for
# submerged cut cells
U_LIMIT = 1e-3
# Cut-cell pressure against hydrostatic, as a fraction of rho g h0
P_LIMIT = 0.01
# Water depths of whole cells, read back from a binary volIntegrate (m)
DEPTH_TOL = 1e-9


def bar_polygon(p):
    """The bar of constant/solids in (x, z)."""
    return np.array([[p["xToe"] - 0.02, -0.01], [p["xCrest0"], p["crest"]],
                     [p["xCrest1"], p["crest"]], [p["xLee"] + 0.02, -0.01]])


def stillWater(a):
    p = parameters(a.case)
    h0 = p["h0"]
    case = FoamCase(a.case)
    log = open(os.path.join(a.case, "log.picinFoam")).read()
    steps = len(re.findall(r"^Time = ", log, re.M))
    check(a.name + ".steps", steps >= 500, "%d time steps (need >= 500)" % steps)

    C = case.cell_centres
    z = C[:, 2]
    umax = tmax = 0.0
    perr = 0.0
    surface = 0.0
    for tw, tn in case.times(include_zero=False):
        U = np.linalg.norm(case.read_field(tn, "U"), axis=1)
        alpha = case.read_field(tn, "alpha.water")
        frac = case.read_field(tn, "fluidFraction")
        cut = (frac > 0) & (frac < 1) & (alpha > 0.5)
        if U[cut].max() > umax:
            umax, tmax = U[cut].max(), tw
        pr = case.read_field(tn, "p")
        perr = max(perr, np.abs(pr[cut] - RHO * G * (h0 - z[cut])).max() / (RHO * G * h0))
        surface = max(surface, U[(alpha > 0.5) & (frac > 0)].max())
    lim = U_LIMIT * np.sqrt(G * h0)
    check(a.name + ".cutCellsAtRest", umax < lim,
          "max|U| in the bar's %d wet cut cells %.3g m/s = %.2g sqrt(g h0) at t = %g "
          "(limit %g sqrt(g h0))" % (cut.sum(), umax, umax / np.sqrt(G * h0), tmax, U_LIMIT))
    check(a.name + ".cutCellPressure", perr < P_LIMIT,
          "largest |p - rho g (h0 - z)| in the cut cells %.3f%% of rho g h0 (limit %g%%)"
          % (100 * perr, 100 * P_LIMIT))
    print("INFO: %s max|U| in all the water %.3g m/s = %.2g sqrt(g h0) (the surface row)"
          % (a.name, surface, surface / np.sqrt(G * h0)))

    counts = [int(m) for m in re.findall(r"^Particles: (\d+)", log, re.M)]
    check(a.name + ".particleCount", len(counts) > 0 and min(counts) == max(counts),
          "particles min %d max %d over the run" % (min(counts), max(counts)))
    t, tname = case.times()[-1]
    X = read_positions(case, tname)[:, [0, 2]]
    nIn = int(inside(bar_polygon(p), X).sum())
    check(a.name + ".noParticleInBar", nIn == 0,
          "%d of %d particles inside the bar at t = %g" % (nIn, len(X), t))


def zone_sizes(log):
    return {int(m.group(1)): int(m.group(2)) for m in
            re.finditer(r"cellSet gauge(\d+)Set now size (\d+)", open(log).read())}


def first_volume(case, n):
    base = os.path.join(case, "postProcessing", "gauge%d" % n)
    d = np.loadtxt(os.path.join(base, sorted(os.listdir(base), key=float)[0],
                                "volFieldValue.dat"), ndmin=2)
    return d[0, 1]


def staircase(a):
    p = parameters(a.case)
    h0, dx, dz = p["h0"], p["dx"], p["dz"]
    zMax = dz * round(0.76 / dz)
    xs = gauge_x(p)
    sizes = zone_sizes(os.path.join(a.case, "log.topoSet"))
    # one column: as many cells as the rows above the bed
    for n, x in enumerate(xs):
        bed = p["crest"] if p["xCrest0"] < x < p["xCrest1"] else (
            0.0 if (x < p["xToe"] or x > p["xLee"]) else None)
        if bed is None:
            continue
        want = int(round((zMax - bed) / dz))
        check("%s.column%d" % (a.name, n), sizes.get(n) == want,
              "gauge %d (x = %g m): %s cells in its zone, one column above the bed at "
              "%g m has %d" % (n, x, sizes.get(n), bed, want))
    # the still water depth over the floor and the crest
    for n, x, depth in ((0, xs[0], h0), (4, p["xBar"], h0 - p["crest"]),
                        (8, p["xStation5"], h0)):
        d = first_volume(a.case, n) / (dx * dx)
        check("%s.depth%d" % (a.name, n), abs(d - depth) < DEPTH_TOL,
              "still water %.10g m deep at x = %g m (%.10g m expected)" % (d, x, depth))
    # picinFoam's gauges at the same x
    pic = os.path.join(a.pic, "postProcessing", "gauges")
    xpic = []
    for root, _, files in os.walk(pic):
        for f in files:
            for line in open(os.path.join(root, f)):
                m = re.match(r"# Gauge \d+ \(([-\d.eE+]+)", line)
                if m:
                    xpic.append(float(m.group(1)))
            break
    ok = len(xpic) == len(xs) and np.allclose(xpic, xs, atol=1e-9)
    check(a.name + ".sameGauges", ok,
          "picinFoam's gauges at x = %s, interFoam's zones at %s" % (
              " ".join("%g" % v for v in xpic), " ".join("%g" % v for v in xs)))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("stillWater"); s.add_argument("name"); s.add_argument("case")
    s = sub.add_parser("staircase"); s.add_argument("name"); s.add_argument("case")
    s.add_argument("pic")
    a = ap.parse_args()
    {"stillWater": stillWater, "staircase": staircase}[a.cmd](a)
    sys.exit(1 if failed() else 0)


if __name__ == "__main__":
    main()
