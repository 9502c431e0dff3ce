#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks of what ParaView and interFoam users expect of picinFoam's output;
prints PASS:/FAIL: lines.

    checks.py ids CASE [--maxCo 0.5]
    checks.py idsRestart FULL_CASE RESTARTED_CASE TIME
    checks.py idsReseed CASE
    checks.py pRgh CASE --depth 0.5 [--hRef 0.5]
    checks.py airVelocity CASE
    checks.py time0 CASE --before DIR --name NAME [--rhoAir R] [--hRef H]
              [--hydrostatic | --pMax P]
    checks.py courant CASE --maxCo 0.5
    checks.py volume CASE --reference CASE_AT_MAXCO_0.5 [--margin 1] [--name N]
"""

import argparse
import math
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
from foamCase import FoamCase, read_foam_file, _strip_header  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402


# Displacement by the density correction per step, cells (see ids)
densityAllowance = 0.05

# Courant number over maxCo, fraction of maxCo: round-off (see courant)
courantTolerance = 1e-6

# Offset of the surface rebuilt from the jittered particles, cells (see pRgh)
surfaceHeads = 0.125


def cloud_dir(case, tname, cloud="particles"):
    return os.path.join(case.path, tname, "lagrangian", cloud)


def read_positions(case, tname, cloud="particles"):
    text = read_foam_file(os.path.join(cloud_dir(case, tname, cloud), "positions"))
    pts = re.findall(r"\(\s*([-+\d.eE]+)\s+([-+\d.eE]+)\s+([-+\d.eE]+)\s*\)"
                     r"\s+-?\d+", text)
    return np.array(pts, dtype=float)


def read_labels(path):
    text = _strip_header(read_foam_file(path))
    m = re.search(r"(\d+)\s*\(", text)
    if m:
        n = int(m.group(1))
        vals = np.array(text[m.end():text.index(")", m.end())].split(),
                        dtype=np.int64)
        if len(vals) != n:
            raise ValueError("%s: size %d, read %d" % (path, n, len(vals)))
        return vals
    m = re.search(r"(\d+)\s*\{\s*(-?\d+)\s*\}", text)
    return np.full(int(m.group(1)), int(m.group(2)), dtype=np.int64)


def read_ids(case, tname, cloud="particles"):
    return read_labels(os.path.join(cloud_dir(case, tname, cloud), "origId"))


def particle_count(case, tname, cloud="particles"):
    """The cloud's particleCount (next new id) of a write time."""
    text = read_foam_file(os.path.join(case.path, tname, "uniform", "lagrangian",
                                       cloud, "cloudProperties"))
    return int(re.search(r"particleCount\s+(\d+)\s*;", text).group(1))


def cloud_times(case):
    return [(t, n) for t, n in case.times()
            if os.path.isfile(os.path.join(cloud_dir(case, n), "origId"))]


def log_steps(path):
    """Simulated times of the steps of a log."""
    return np.array([float(v) for v in
                     re.findall(r"^Time = (\S+)", open(path).read(), re.M)])


def cell_size(case):
    lo, hi = case.cell_bounds
    return (hi - lo).max(axis=0)


def ids(args):
    case = FoamCase(args.case)
    times = cloud_times(case)
    if len(times) < 2:
        check("ids.times", False, "fewer than two write times with a cloud")
        return
    (t1, n1), (t2, n2) = times[0], times[1]
    i1, i2 = read_ids(case, n1), read_ids(case, n2)
    check("ids.unique", len(np.unique(i1)) == len(i1) and len(np.unique(i2)) == len(i2),
          "%d and %d ids at t = %g and %g, each id once" % (len(i1), len(i2), t1, t2))
    same = np.array_equal(np.sort(i1), np.sort(i2))
    check("ids.sameSet", same,
          "ids at t = %g: %d..%d, at t = %g: %d..%d (no reseeding: the same set)"
          % (t1, i1.min(), i1.max(), t2, i2.min(), i2.max()))
    if not same:
        return

    # Between two writes a particle moves at most maxCo cells per step (the
    # Courant control) plus its displacement by the density correction,
    # which relaxes a fraction densityCorrection (0.05) of the density error
    # per step: allow maxCo + 0.05 cells per step. Measured on this run:
    # at most 0.489 cells per step over all pairs of writes (0.506 before
    # every step kept to maxCo); a renumbered cloud moves ids by the size
    # of the water column (70 cells)
    steps = log_steps(os.path.join(case.path, "log.picinFoam"))
    h = cell_size(case)
    h = np.where(h > 0, h, 1)
    worst = (0.0, 0.0, 0, 0.0, 0.0)
    sameAll = True
    for (ta, na), (tb, nb) in zip(times[:-1], times[1:]):
        ia, ib = read_ids(case, na), read_ids(case, nb)
        if not np.array_equal(np.sort(ia), np.sort(ib)):
            sameAll = False
            break
        nSteps = int(np.sum((steps > ta + 1e-12) & (steps <= tb + 1e-12)))
        xa, xb = read_positions(case, na), read_positions(case, nb)
        d = (np.abs(xb[np.argsort(ib)] - xa[np.argsort(ia)]) / h).max()
        if d / max(nSteps, 1) > worst[0]:
            worst = (d / max(nSteps, 1), d, nSteps, ta, tb)
    check("ids.sameSetAll", sameAll,
          "the same %d ids at all %d write times" % (len(i1), len(times)))
    limit = args.maxCo + densityAllowance
    check("ids.continuous", sameAll and worst[0] < limit,
          "largest move of one id between writes: %.2f cells in %d steps"
          " (t = %g to %g), %.3f cells per step (limit maxCo + %g = %g)"
          % (worst[1], worst[2], worst[3], worst[4], worst[0], densityAllowance, limit))


def idsRestart(args):
    full = FoamCase(args.full)
    rest = FoamCase(args.restarted)
    tr = rest._time_name(args.time)
    ir = read_ids(rest, tr)
    start = [n for t, n in cloud_times(rest) if t < args.time - 1e-12][-1]
    i0 = read_ids(rest, start)
    check("ids.restart", np.array_equal(np.sort(ir), np.sort(i0)),
          "restarted from t = %s: %d ids at t = %s, the same set as the %d read"
          % (start, len(ir), tr, len(i0)))
    tf = full._time_name(args.time)
    xf, xr = read_positions(full, tf), read_positions(rest, tr)
    iff = read_ids(full, tf)
    h = cell_size(full)
    if np.array_equal(np.sort(iff), np.sort(ir)):
        d = np.abs(xf[np.argsort(iff)] - xr[np.argsort(ir)]) / np.where(h > 0, h, 1)
        # The restarted run solves from a zero initial pressure guess: it
        # departs from the continuous run by the linear solvers' tolerance
        # only; one cell is far above that and far below a renumbering
        check("ids.restartSamePaths", np.median(d.max(axis=1)) < 1.0,
              "same id, continuous against restarted at t = %s: median move"
              " %.3g cells, largest %.3g" % (tr, np.median(d.max(axis=1)), d.max()))
    else:
        check("ids.restartSamePaths", False,
              "continuous and restarted runs hold different ids at t = %s" % tr)
    pc = particle_count(rest, tr)
    check("ids.restartNextId", pc > ir.max(),
          "particleCount %d written at t = %s above every id (largest %d)"
          % (pc, tr, ir.max()))


def idsReseed(args):
    case = FoamCase(args.case)
    times = cloud_times(case)
    seen = set()
    gone = set()
    ok = True
    detail = []
    nNew = 0
    nGone = 0
    prev = None
    for t, n in times:
        i = read_ids(case, n)
        s = set(i.tolist())
        if len(s) != len(i):
            ok = False
            detail.append("t = %s: duplicate ids" % n)
        if prev is not None:
            new = s - prev[1]
            nNew += len(new)
            if new and min(new) < prev[2]:
                ok = False
                detail.append("t = %s: new id %d below the particleCount %d of t = %s"
                              % (n, min(new), prev[2], prev[0]))
            back = s & gone
            if back:
                ok = False
                detail.append("t = %s: %d removed ids back" % (n, len(back)))
            removed = prev[1] - s
            nGone += len(removed)
            gone |= removed
        seen |= s
        prev = (n, s, particle_count(case, n))
    added = sum(int(a) for a in re.findall(r"reseeded: \+(\d+)",
                                           open(os.path.join(case.path, "log.picinFoam")).read()))
    check("ids.reseed", ok and added > 0 and nNew > 0,
          "%d particles added by reseeding (log), %d new and %d removed ids"
          " seen over %d writes: new ids above every id given before, none"
          " reused%s" % (added, nNew, nGone, len(times),
                         ("; " + "; ".join(detail[:3])) if detail else ""))


def pRgh(args):
    """p_rgh = p - rho gh as interFoam's, in the air and in the water."""
    case = FoamCase(args.case)
    g = case.read_g()
    gmag = np.linalg.norm(g)
    C = case.cell_centres
    lo, hi = case.bounds
    up = -g / gmag
    dy = (case.cell_bounds[1] - case.cell_bounds[0]) @ up
    dy = dy.max()
    rho = 1000.0
    scale = rho * gmag * args.depth
    # With the surface at depth above the floor, at rest p = rho g (depth -
    # y) in the water and 0 in the air, so p_rgh = rho g (depth - hRef)
    # in the water (rho = rho_water) and 0 in the air (rho_air = 0)
    expected = rho * gmag * (args.depth - args.hRef)
    airMax = 0.0
    waterErr = 0.0
    nAir = nWater = 0
    for t, n in case.times():
        if not case.has_field(n, "p_rgh"):
            continue
        a = case.read_field(n, "alpha.water")
        pr = case.read_field(n, "p_rgh")
        air, water = a == 0, a == 1
        nAir, nWater = air.sum(), water.sum()
        airMax = max(airMax, np.abs(pr[air]).max())
        waterErr = max(waterErr, np.abs(pr[water] - expected).max())
    tag = "hRef%g" % args.hRef
    # Air cells: p is held at zero there (a unit row of the pressure
    # matrix), so p_rgh = p - 0 gh is zero to round-off
    check("pRgh.air.%s" % tag, nAir > 0 and airMax <= 1e-9 * scale,
          "largest |p_rgh| in %d air cells (alpha.water = 0) %.3g Pa (limit"
          " 1e-9 rho g h = %.3g Pa; rho g y at the top %.0f Pa)"
          % (nAir, airMax, 1e-9 * scale, rho * gmag * (hi @ up - lo @ up)))
    # Water cells: the surface the pressure sees is rebuilt from the
    # particles, seeded with a jitter of half a sub-cell (a quarter cell at
    # 4 per cell), i.e. up to an eighth of a cell off their lattice: an
    # eighth of a cell of hydrostatic head bounds the surface's offset
    # (measured on this tank: 11.6 Pa, 0.06 cells, at time 0, 3.4 Pa later)
    lim = surfaceHeads * rho * gmag * dy
    check("pRgh.water.%s" % tag, nWater > 0 and waterErr <= lim,
          "largest |p_rgh - rho g (h - hRef)| in %d water cells %.3g Pa, against"
          " rho g (h - hRef) = %.1f Pa (limit %g of a cell's head, %.3g Pa)"
          % (nWater, waterErr, expected, surfaceHeads, lim))


def airVelocity(args):
    """U is the liquid's velocity: zero in cells without liquid."""
    case = FoamCase(args.case)
    worst = (0.0, None)
    water = 0.0
    n = 0
    for t, name in case.times(include_zero=False):
        if not case.has_field(name, "U"):
            continue
        a = case.read_field(name, "alpha.water")
        U = np.linalg.norm(case.read_field(name, "U"), axis=1)
        n += 1
        if (a == 0).any() and U[a == 0].max() >= worst[0]:
            worst = (U[a == 0].max(), name)
        if (a > 0).any():
            water = max(water, U[a > 0].max())
    check("U.air", n > 0 and worst[0] == 0,
          "largest |U| over cells with alpha.water = 0 at %d write times: %.3g"
          " m/s%s (limit 0; in the liquid up to %.3g m/s)"
          % (n, worst[0], (" at t = %s" % worst[1]) if worst[0] else "", water))


def time0(args):
    """The start time holds U, p and p_rgh; what was there is untouched."""
    import filecmp
    case = FoamCase(args.case)
    tag = args.name
    t0 = case.times()[0][1]
    d0 = os.path.join(case.path, t0)
    names = ["U", "p", "p_rgh"]
    have = [n for n in names if case.has_field(t0, n)]
    check("time0.fields.%s" % tag, len(have) == 3,
          "start time %s holds %s (need U, p, p_rgh)" % (t0, " ".join(have) or "none of them"))
    before = sorted(os.listdir(args.before))
    changed = [f for f in before
               if not os.path.isfile(os.path.join(d0, f))
               or not filecmp.cmp(os.path.join(args.before, f), os.path.join(d0, f), shallow=False)]
    check("time0.untouched.%s" % tag, not changed,
          "files there before the run (%s) byte for byte unchanged%s"
          % (" ".join(before), ("; changed: " + " ".join(changed)) if changed else ""))
    if len(have) < 3:
        return

    a = case.read_field(t0, "alpha.water")
    U = np.linalg.norm(case.read_field(t0, "U"), axis=1)
    p = case.read_field(t0, "p")
    pr = case.read_field(t0, "p_rgh")
    g = case.read_g()
    C = case.cell_centres
    lo, hi = case.bounds
    gmag = np.linalg.norm(g)
    span = gmag * 1000.0 * np.abs((hi - lo) @ (g / gmag))
    # Both cases start at rest: U is zero everywhere
    check("time0.U.%s" % tag, U.max() == 0,
          "largest |U| at %s: %.3g m/s (the particles start at rest)" % (t0, U.max()))
    rho = a * 1000.0 + (1 - a) * args.rhoAir
    err = np.abs(pr - (p - rho * ((C @ g) + gmag * args.hRef))).max()
    # writePrecision 8: round-off of 8 significant digits of rho g y
    check("time0.pRgh.%s" % tag, err <= 1e-7 * span,
          "p_rgh = p - rho gh at %s with alpha.water and rho_air %g, hRef %g:"
          " largest difference %.3g Pa (limit 1e-7 rho g H = %.3g Pa)"
          % (t0, args.rhoAir, args.hRef, err, 1e-7 * span))
    if args.hydrostatic:
        # Water at rest: the first-step pressure is the hydrostatic one the
        # run keeps, up to the surface's offset as in pRgh.water (measured:
        # 16.1 Pa, 0.08 cells, in the surface row: the jittered seeding's
        # surface relaxes)
        t1 = case.times()[1][1]
        p1 = case.read_field(t1, "p")
        dy = abs(((case.cell_bounds[1] - case.cell_bounds[0]) @ (-g / gmag)).max())
        lim = surfaceHeads * 1000.0 * gmag * dy
        d = np.abs(p - p1).max()
        check("time0.p.%s" % tag, d <= lim,
              "largest |p(%s) - p(%s)| %.3g Pa, bottom p %.1f Pa (limit %g of"
              " a cell's head, %.3g Pa)" % (t0, t1, d, p.max(), surfaceHeads, lim))
    else:
        # A released column: its first-step pressure lies between zero and
        # the hydrostatic pressure under the column's height
        check("time0.p.%s" % tag, p.min() >= -1e-6 * args.pMax and 0 < p.max() <= args.pMax,
              "p at %s from %.3g to %.1f Pa (limits 0 and rho g H = %.1f Pa)"
              % (t0, p.min(), p.max(), args.pMax))


def courant(args):
    """The particle Courant number of every step is at most maxCo."""
    text = open(os.path.join(args.case, "log.picinFoam")).read()
    co = np.array([float(v) for v in
                   re.findall(r"^Courant Number mean: \S+ max: (\S+)", text, re.M)])
    redo = len(re.findall(r"step taken again", text))
    # Every step keeps each particle within maxCo (the density correction
    # that follows the check carries no particle beyond it); the log
    # prints 8 significant digits
    lim = args.maxCo * (1 + courantTolerance)
    check("courant.maxCo", len(co) > 0 and co.max() <= lim,
          "largest particle Courant number over %d steps %.8g (limit maxCo %g"
          " + %g%%, %.8g); %d steps taken again shorter"
          % (len(co), co.max() if len(co) else float("nan"), args.maxCo,
             100 * courantTolerance, lim, redo))


def writeTimes(args):
    """Every written time is a multiple of writeInterval, by name as Time
    names it at the case's timePrecision; the run ends at endTime exactly
    and, as OpenFOAM's Time does, writes there when endTime is a write
    time."""
    names = sorted((d for d in os.listdir(args.case)
                    if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"),
                   key=float)
    onGrid = lambda t: abs(t / args.interval - round(t / args.interval)) < 1e-9
    off = [n for n in names if not onGrid(float(n)) and n not in args.extra]
    check("writeTimes.interval", len(names) > 0 and not off,
          "%d written times, %d off the multiples of %g: %s"
          % (len(names), len(off), args.interval, " ".join(off[:5])))
    text = open(os.path.join(args.case, args.log)).read()
    times = re.findall(r"^Time = (\S+)", text, re.M)
    last = times[-1] if times else "none"
    check("writeTimes.endTime", last == "%g" % args.endTime,
          "the run's last time %s, endTime %g" % (last, args.endTime))
    lastWrite = args.interval * math.floor(args.endTime / args.interval + 1e-9)
    check("writeTimes.lastWrite", bool(names) and names[-1] == "%g" % lastWrite,
          "last written time %s, the last write time up to endTime %g"
          % (names[-1] if names else "none", lastWrite))


def log_volumes(case):
    text = open(os.path.join(case, "log.picinFoam")).read()
    return np.array([float(v) for v in re.findall(r"level-set volume: (\S+)%", text)])


def volume(args):
    """Level-set volume at a large maxCo against the case at maxCo 0.5."""
    v = log_volumes(args.case)
    v0 = log_volumes(args.reference)
    worst, worst0 = np.abs(v).max(), np.abs(v0).max()
    lim = worst0 + args.margin
    check(args.name, len(v) > 0 and worst <= lim,
          "largest |level-set volume change| %.2f%% over %d steps, at maxCo 0.5"
          " %.2f%% over %d steps (limit that + %g points, %.2f%%)"
          % (worst, len(v), worst0, len(v0), args.margin, lim))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("ids"); p.add_argument("case")
    p.add_argument("--maxCo", type=float, default=0.5)
    p.set_defaults(func=ids)
    p = sub.add_parser("idsRestart"); p.add_argument("full"); p.add_argument("restarted")
    p.add_argument("time", type=float)
    p.set_defaults(func=idsRestart)
    p = sub.add_parser("idsReseed"); p.add_argument("case")
    p.set_defaults(func=idsReseed)
    p = sub.add_parser("pRgh"); p.add_argument("case")
    p.add_argument("--depth", type=float, default=0.5)
    p.add_argument("--hRef", type=float, default=0.0)
    p.set_defaults(func=pRgh)
    p = sub.add_parser("airVelocity"); p.add_argument("case")
    p.set_defaults(func=airVelocity)
    p = sub.add_parser("time0"); p.add_argument("case")
    p.add_argument("--before", required=True)
    p.add_argument("--name", required=True)
    p.add_argument("--rhoAir", type=float, default=0.0)
    p.add_argument("--hRef", type=float, default=0.0)
    p.add_argument("--hydrostatic", action="store_true")
    p.add_argument("--pMax", type=float, default=0.0)
    p.set_defaults(func=time0)
    p = sub.add_parser("courant"); p.add_argument("case")
    p.add_argument("--maxCo", type=float, default=0.5)
    p.set_defaults(func=courant)
    p = sub.add_parser("writeTimes"); p.add_argument("case")
    p.add_argument("--interval", type=float, required=True)
    p.add_argument("--endTime", type=float, required=True)
    p.add_argument("--log", default="log.picinFoam")
    p.add_argument("--extra", nargs="*", default=[],
                   help="other times expected (an earlier run's end)")
    p.set_defaults(func=writeTimes)
    p = sub.add_parser("volume"); p.add_argument("case")
    p.add_argument("--reference", required=True)
    p.add_argument("--margin", type=float, default=1.0)
    p.add_argument("--name", default="volume")
    p.set_defaults(func=volume)
    args = ap.parse_args()
    try:
        args.func(args)
    except Exception as e:  # a check that cannot run has failed
        check(args.cmd + ".error", False, "%s: %s" % (type(e).__name__, e))
    return 1 if failed() else 0


if __name__ == "__main__":
    sys.exit(main())
