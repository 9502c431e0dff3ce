#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Assertions on a still tank's run; prints PASS:/FAIL: lines.

    checks.py NAME CASE --depth H --end E [--limit F] [--from T] [--volume P]
              [--sub-cells M]

NAME.finished  the run reached its endTime E
NAME.rest      the largest speed of a particle and of a liquid cell
               (alpha.water > 0.5, not solid) over the write times from T on
               is at most F sqrt(g H)
NAME.volume    the level-set volume of the log stays within P percent of
               the first step's over the whole run
NAME.jittered  most particles are off the seeding's lattice (the case seeds
               with jitter: a regular lattice would make the rest trivial;
               M rows of the lattice per cell)
"""

import argparse
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
from foamCase import FoamCase, read_foam_file  # noqa: E402
sys.path.insert(0, os.path.join(here, ".."))
from testCheck import check, failed  # noqa: E402


# Off the lattice: farther than this fraction of a sub-cell from its point
# (round-off of the written positions is 1e-8 of a cell)
latticeTol = 1e-3

# Most particles are jittered: those next to the surface, the walls and the
# solids stay on the lattice, a few percent of the tank's
minJittered = 0.5


def vectors(path):
    text = read_foam_file(path)
    v = re.findall(r"\(\s*([-+\d.eE]+)\s+([-+\d.eE]+)\s+([-+\d.eE]+)\s*\)", text)
    return np.array(v, dtype=float)


def particleFile(case, tname, field):
    return os.path.join(case.path, tname, "lagrangian", "particles", field)


def liquidSpeed(case, tname):
    U = case.read_field(tname, "U")
    wet = case.read_field(tname, "alpha.water") > 0.5
    if case.has_field(tname, "fluidFraction"):
        wet &= case.read_field(tname, "fluidFraction") > 0
    return np.linalg.norm(U[wet], axis=1).max()


def rest(a, case, c):
    rows = []
    for tw, tn in case.times(include_zero=False):
        if tw < a.start - 1e-9:
            continue
        up = np.linalg.norm(vectors(particleFile(case, tn, "U")), axis=1).max()
        rows.append((max(up, liquidSpeed(case, tn)), up, tw))
    if not rows:
        check(a.name + ".rest", False, "no write time from t = %g s" % a.start)
        return
    u, up, tw = max(rows)
    lim = a.limit * c
    check(a.name + ".rest", u <= lim,
          "max speed %.3g m/s = %.3g sqrt(g h) (particles %.3g sqrt(g h)) at t = %g"
          " over %d write times from %g s (limit %g sqrt(g h) = %.3g m/s)"
          % (u, u / c, up / c, tw, len(rows), a.start, a.limit, lim))


def volume(a, log):
    v = np.array([float(x) for x in re.findall(r"level-set volume: ([-+\d.eE]+)%", log)])
    if v.size == 0:
        check(a.name + ".volume", False, "no level-set volume in the log")
        return
    i = np.abs(v).argmax()
    check(a.name + ".volume", abs(v[i]) <= a.volume,
          "level-set volume within %.4f%% of the first step's over %d steps"
          " (largest at step %d; final %.4f%%; limit %g%%)"
          % (abs(v[i]), v.size, i + 1, v[-1], a.volume))


def jittered(a, case, tname):
    X = vectors(particleFile(case, tname, "x"))
    lo, hi = case.cell_bounds
    h = hi[0] - lo[0]
    s = (X - case.bounds[0]) / h * a.sub_cells
    off = np.abs(s - np.floor(s) - 0.5)[:, :2].max(axis=1)
    frac = (off > latticeTol).mean()
    check(a.name + ".jittered", frac >= minJittered,
          "%.1f%% of %d particles off the seeding lattice at t = %s (need %g%%)"
          % (100 * frac, len(X), tname, 100 * minJittered))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("name")
    ap.add_argument("case")
    ap.add_argument("--depth", type=float, required=True)
    ap.add_argument("--limit", type=float, default=1e-3)
    ap.add_argument("--from", dest="start", type=float, default=0.5)
    ap.add_argument("--volume", type=float, default=0.05)
    ap.add_argument("--sub-cells", type=int, default=2)
    ap.add_argument("--end", type=float, required=True)
    a = ap.parse_args()

    case = FoamCase(a.case)
    c = np.sqrt(np.linalg.norm(case.read_g()) * a.depth)
    log = open(os.path.join(a.case, "log.picinFoam")).read()
    times = case.times(include_zero=False)
    done = bool(times) and abs(times[-1][0] - a.end) < 1e-6 and re.search(r"^End$", log, re.M)
    check(a.name + ".finished", bool(done), "last write time %s of endTime %g"
          % (times[-1][1] if times else "none", a.end))
    if not times:
        return 1
    rest(a, case, c)
    volume(a, log)
    jittered(a, case, times[-1][1])
    return 1 if failed() else 0


if __name__ == "__main__":
    sys.exit(main())
