#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks of the stability suite (validation/stability/Allrun): one line
PASS:/FAIL: per check, non-zero exit on a failure.

  stability.py sloshing CASE --a A --L L --h H --steps N
  stability.py obstacle CASE_maxCo0.5 CASE_maxCo2 CASE_maxCo5

Both read postProcessing/balance/0/liquidBalance.dat (the liquidBalance
function object: particles, volume, level-set volume, momentum, kinetic,
potential and total energy per unit width) and the solver's log."""
import argparse
import re
import sys

import numpy as np

RHO, G = 1000.0, 9.81
failed = False


def check(name, ok, detail):
    global failed
    print("%s: stability.%s %s" % ("PASS" if ok else "FAIL", name, detail))
    failed |= not ok


def balance(case):
    return np.loadtxt(case + "/postProcessing/balance/0/liquidBalance.dat",
                      comments="#")


def log(case):
    return open(case + "/log.picinFoam").read()


def steps(text):
    m = re.search(r"picinFoam cost over (\d+) steps", text)
    return int(m.group(1)) if m else 0


def sloshing(args):
    d = balance(args.case)
    t, n, lsv, E = d[:, 0], d[:, 1], d[:, 3], d[:, 9]
    L, h, a = args.L, args.h, args.a
    k = np.pi/L
    T = 2*np.pi/np.sqrt(G*k*np.tanh(k*h))
    # Energy of the standing wave at its extreme, per unit width
    Ewave = 0.25*RHO*G*a*a*L

    nSteps = steps(log(args.case))
    check("sloshing.steps", nSteps >= args.steps,
          "%d steps (asked %d)" % (nSteps, args.steps))
    check("sloshing.particles", n.min() == n.max(),
          "count %d .. %d" % (n.min(), n.max()))
    dv = np.abs(lsv/lsv[0] - 1).max()
    # The limit
    check("sloshing.volume", dv <= 0.005,
          "level-set volume within %.3f%% of the start (limit 0.5%%)"
          % (100*dv))

    # The particles' energy, measured at the end of each step, swings
    # within a period by about omega dt of itself (positions and
    # velocities a step apart, as in any symplectic integrator): the
    # blocks of ten periods remove that.
    block = 10*T
    nb = int(t[-1]//block)
    blocks = [(t >= b*block) & (t < (b + 1)*block) for b in range(nb)]

    # The motion: the largest kinetic energy per block. An instability
    # feeds it; the damping of FLIP's PIC part takes it to zero (1e-5 of
    # the wave energy after 120 periods on the 100 x 60 grid, 2026-12-15)
    K = d[:, 7]
    kmax = np.array([K[m].max() for m in blocks])
    krise = max((kmax[b] - kmax[:b].min() for b in range(1, nb)),
                default=0.0)
    check("sloshing.kinetic", nb >= 2 and krise <= 0.01*Ewave,
          "%d blocks of 10 periods: largest rise of a block's largest"
          " kinetic energy above an earlier block's %.3g J/m (limit 1%% of"
          " the wave energy %.4f); first block %.4f, last %.3g"
          % (nb, krise, Ewave, kmax[0], kmax[-1]))

    # The total: what is left when the motion has died is the potential
    # energy of the particles' arrangement, which the density correction
    # reshuffles (a centroid moving by micrometres): block means rose by
    # up to 2.4% (50 x 30 grid, 10^4 steps) and 3.5%
    # (100 x 60, fixed step, 10^5 steps, after the motion had died) of the wave energy
    # above an earlier block (2026-12-15). 5% of the wave energy stays
    # above that.
    means = np.array([E[m].mean() for m in blocks])
    rise = max((means[b] - means[:b].min() for b in range(1, nb)),
               default=0.0)
    tol = 0.05*Ewave
    check("sloshing.energy", nb >= 2 and rise <= tol,
          "largest rise of a block's mean energy above an earlier block's"
          " %.4f J/m (limit %.4f = 5%% of the wave energy); the last"
          " block's mean is %.4f below the first's"
          % (rise, tol, means[0] - means[-1]))
    start = E[0]
    check("sloshing.energyBound", (E - start).max() <= 0.1*Ewave,
          "energy at most %.4f J/m above the start (limit 10%% of the wave"
          " energy: the swing within a period)" % (E - start).max())


def courantMax(text):
    co = [float(x) for x in
          re.findall(r"Courant Number mean: \S+ max: (\S+)", text)]
    return max(co) if co else float("inf")


def obstacle(args):
    # Limits per maxCo on tutorials/damBreak/picinFoam, (level-set volume
    # loss, potential-energy history against maxCo 0.5's as a fraction of
    # the energy released). Measured (2026-12-15): to 1 s the volume falls
    # by at most 1.42, 0.90 and 0.83% at maxCo 0.5, 2 and 5, the history
    # is 2.5% and 6.9% off; to 2 s 1.36, 1.08 and 1.20%.
    # To 1 s maxCo 5 is held to the 1%; the other volume limits
    # are the measured values with a margin; the history limits follow a
    # first-order error in time, 4 and 10 times maxCo 0.5's steps.
    if args.long:
        limits = {0.5: (0.02, None), 2: (0.015, 0.05), 5: (0.015, 0.12)}
    else:
        limits = {0.5: (0.02, None), 2: (0.015, 0.05), 5: (0.01, 0.12)}
    ref = balance(args.cases[0])
    released = ref[0, 8] - ref[:, 8].min()
    for case in args.cases:
        co = float(re.search(r"maxCo([0-9.]+)$", case.rstrip("/")).group(1))
        volLimit, histLimit = limits[co]
        tag = "obstacle.maxCo%g" % co
        text = log(case)
        d = balance(case)
        ok = "\nEnd" in text
        check(tag + ".finished", ok, "%d steps" % steps(text))
        if not ok:
            continue
        # The progress line: the end time reached, with the particles
        # and the volume change
        prog = re.findall(r"Progress: t = (\S+) of (\S+) s \(([0-9.]+)%\)"
                          r".*?(\d+) particles, level-set volume (\S+)%",
                          text)
        ok = bool(prog) and float(prog[-1][2]) == 100 \
            and int(prog[-1][3]) == int(d[-1, 1])
        check(tag + ".progress", ok,
              "last progress line %s" % (prog[-1:] or "missing"))
        cmax = courantMax(text)
        check(tag + ".courant", cmax <= co*(1 + 1e-9),
              "largest particle Courant number %.4f (maxCo %g)" % (cmax, co))
        n = d[:, 1]
        check(tag + ".particles", n.min() == n.max(),
              "count %d .. %d" % (n.min(), n.max()))
        E = d[:, 9]
        # The energy can only fall: no inflow, no work on the liquid
        rise = (E - E[0]).max()/released
        check(tag + ".energy", rise <= 1e-6,
              "largest energy above the start %.2e of the energy released;"
              " at the end %.4f J/m, start %.4f" % (rise, E[-1], E[0]))
        loss = -(d[:, 3]/d[0, 3] - 1).min()
        check(tag + ".volume", loss <= volLimit,
              "level-set volume at most %.2f%% below the start (limit %g%%)"
              % (100*loss, 100*volLimit))
        if histLimit is not None:
            P = np.interp(ref[:, 0], d[:, 0], d[:, 8])
            err = np.sqrt(np.mean((P - ref[:, 8])**2))/released
            check(tag + ".history", err <= histLimit,
                  "potential energy against maxCo 0.5: RMS %.2f%% of the"
                  " energy released (limit %g%%)" % (100*err, 100*histLimit))


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    s = sub.add_parser("sloshing")
    s.add_argument("case")
    s.add_argument("--a", type=float, required=True)
    s.add_argument("--L", type=float, required=True)
    s.add_argument("--h", type=float, required=True)
    s.add_argument("--steps", type=int, required=True)
    o = sub.add_parser("obstacle")
    o.add_argument("cases", nargs=3)
    o.add_argument("--long", action="store_true",
                   help="the long form's limits (to 2 s)")
    args = p.parse_args()
    {"sloshing": sloshing, "obstacle": obstacle}[args.what](args)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
