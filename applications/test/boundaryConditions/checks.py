# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks of the boundaryConditions test: each prints PASS:/FAIL: and
exits non-zero on failure.

  stokes <name> <case> <time> <nu> <U0> <rest|moving>
      Stokes' first problem at mid-length of the channel case: the written
      U against U0 erf(y/(2 sqrt(nu t))) (water sliding over a floor at
      rest) or U0 erfc(...) (water at rest over a sliding floor)
  hydrostatic <name> <case> <time> <depth>
      a tank full to its open top: p = rho g (depth - y) at the cell
      centres (p = 0 at the open face), the water at rest, nothing left
  jet <name> <case>
      water thrown out of the open top: the particle balance closes
      exactly, the water leaves when it reaches the top, the level-set
      volume plus the water that left is the initial volume
"""
import math
import os
import re
import sys

# Channel of cases/channel: 160 x 20 cells of 0.005 m, water 16 cells deep
NX, NY, H = 160, 20, 0.005
WATER_ROWS = 16

# Three-point Laplacian with the wall half a cell away, 2 sqrt(nu t) = 4
# cells at t = 0.2 s: the profile is 1.1% of U0 off at most (measured
# 2026-12-15), the slip floor 86% at the first face. 2% of U0 leaves room
# for the particles' FLIP noise and tells the two apart
STOKES_TOL = 0.02

# Water at rest in a full tank: the particles' noise moves it at about
# 2e-5 m/s, and the pressure is within 6.3e-6 of rho g depth of the
# hydrostatic one (measured 2026-12-15); 1e-4 of it is far below the
# rho g h/2 = 1/40 of it that p = 0 at the cell centre instead of the face
# would give, and a lid (no p = 0 anywhere) leaves p undetermined
HYDROSTATIC_TOL = 1e-4
REST_SPEED = 1e-3

# A splash of some 20 cells: the level set's volume of a flying blob
# strays by up to 3.4% (measured 2026-12-15, 0.02 m cells); at the end,
# the water left in the tank lies on its floor
JET_VOLUME_TOL = 5.0

# The highest particle of the blob starts 0.095 m up at 4 m/s and reaches
# the open top (0.4 m) ballistically at 0.085 s; the floor holds the
# bottom of the blob back for the first steps: the first particles may
# leave up to 0.015 s later
JET_ARRIVAL = 0.085
JET_ARRIVAL_LATE = 0.015


def report(ok, name, details):
    print("%s: %s %s" % ("PASS" if ok else "FAIL", name, details))
    return ok


def internal_field(path):
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*\d+\s*\((.*?)\n\)\s*;",
                  txt, re.S)
    if not m:
        raise ValueError("%s: no nonuniform internalField" % path)
    if m.group(1) == "vector":
        return [tuple(map(float, v.split()))
                for v in re.findall(r"\(([^()]*)\)", m.group(2))]
    return list(map(float, m.group(2).split()))


def stokes(name, case, time, nu, U0, mode):
    U = internal_field(os.path.join(case, time, "U"))
    t = float(time)
    delta = 2*math.sqrt(float(nu)*t)
    U0 = float(U0)
    i = NX//2
    worst, yWorst = 0.0, 0.0
    for j in range(WATER_ROWS):
        y = (j + 0.5)*H
        exact = math.erf(y/delta) if mode == "rest" else math.erfc(y/delta)
        u = 0.5*(U[j*NX + i - 1][0] + U[j*NX + i][0])/U0
        if abs(u - exact) > worst:
            worst, yWorst = abs(u - exact), y
    return report(worst <= STOKES_TOL, name,
                  "U against Stokes' first problem at t = %s s: largest"
                  " deviation %.4f U0 at y = %.4f m (tolerance %.2f)"
                  % (time, worst, yWorst, STOKES_TOL))


def hydrostatic(name, case, time, depth):
    p = internal_field(os.path.join(case, time, "p"))
    U = internal_field(os.path.join(case, time, "U"))
    n = int(round(math.sqrt(len(p))))
    h = float(depth)/n
    scale = 1000*9.81*float(depth)
    worst = max(abs(v - 1000*9.81*(float(depth) - (c//n + 0.5)*h))/scale
                for c, v in enumerate(p))
    speed = max(math.sqrt(a*a + b*b + c*c) for a, b, c in U)
    log = open(os.path.join(case, "log.picinFoam")).read()
    left = re.findall(r"left in all: (\d+)", log)
    nLeft = int(left[-1]) if left else -1
    ok = worst <= HYDROSTATIC_TOL and speed <= REST_SPEED and nLeft == 0
    return report(ok, name,
                  "full tank, open top at t = %s s: p within %.2g of"
                  " rho g depth of the hydrostatic (tolerance %.0e), largest"
                  " |U| %.2g m/s, particles left %d"
                  % (time, worst, HYDROSTATIC_TOL, speed, nLeft))


def jet(name, case):
    log = open(os.path.join(case, "log.picinFoam")).read()
    seeded = int(re.search(r"Seeded (\d+) particles", log).group(1))
    bal = re.search(r"Particle balance: (\d+) at the start = (\d+) inside"
                    r" \+ (\d+) left", log)
    if not bal:
        return report(False, name, "no particle balance in the log (nothing"
                      " left through an open patch)")
    n0, inside, left = map(int, bal.groups())
    # Per step: the time of the step and the particles that left in it
    steps = re.split(r"^Time = ", log, flags=re.M)[1:]
    leftSum, first = 0, None
    for s in steps:
        m = re.search(r"left through atmosphere: (\d+)", s)
        if m:
            leftSum += int(m.group(1))
            if first is None:
                first = float(s.split()[0])
    last = [float(v) for v in
            re.findall(r"level-set volume \+ left: (\S+)%", log)][-1]
    ok = (n0 == seeded and n0 == inside + left and leftSum == left
          and left > n0//2 and first is not None
          and JET_ARRIVAL <= first <= JET_ARRIVAL + JET_ARRIVAL_LATE
          and abs(last) <= JET_VOLUME_TOL)
    return report(ok, name,
                  "%d particles = %d inside + %d left (the steps' counts"
                  " sum to %d); the first left in the step to %s s"
                  " (ballistic %.3f s); level-set volume + left at the end"
                  " %+.2f%% (tolerance %.0f%%)"
                  % (n0, inside, left, leftSum, first, JET_ARRIVAL, last,
                     JET_VOLUME_TOL))


if __name__ == "__main__":
    checks = {"stokes": stokes, "hydrostatic": hydrostatic, "jet": jet}
    try:
        ok = checks[sys.argv[1]](*sys.argv[2:])
    except (OSError, ValueError, AttributeError, IndexError) as e:
        ok = report(False, sys.argv[2] if len(sys.argv) > 2 else "?",
                    "could not check: %s" % e)
    sys.exit(0 if ok else 1)
