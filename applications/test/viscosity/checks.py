#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Amplitude of the shear mode u_x = A(t) cos(pi y/h) in the middle of the
tank (the columns of the middle fifth of its length, away from the end
walls, which block the flow within about a depth of them) against
A0 exp(-nu (pi/h)^2 t), from the written U of the liquid.

    checks.py CASE [--tag name] [--tol fraction] [--ref CASE2 --reftol f]

Prints PASS:/FAIL: lines; exits non-zero on a failure."""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np


def settings(case):
    text = open(os.path.join(case, "system/caseSettings")).read()
    return {k: v for k, v in re.findall(r"(\w+)\s+([^;\s]+);", text)}


def readU(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(",
                  text)
    if not m:
        m2 = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", text)
        return None if not m2 else float(m2.group(1).split()[0])
    n = int(m.group(1))
    body = text[m.end():]
    vals = re.findall(r"\(([^()]*)\)", body)[:n]
    return np.array([float(v.split()[0]) for v in vals])


def amplitudes(case):
    s = settings(case)
    nx, ny, nz = int(s["nx"]), int(s["ny"]), int(s["nz"])
    h, Y = float(s["h"]), float(s["Y"])
    dy = Y/ny
    yc = (np.arange(ny) + 0.5)*dy
    wet = yc < h
    basis = np.cos(np.pi*yc[wet]/h)
    i0, i1 = int(0.4*nx), int(0.6*nx)
    out = []
    for d in glob.glob(os.path.join(case, "[0-9]*")):
        t = os.path.basename(d)
        try:
            tv = float(t)
        except ValueError:
            continue
        f = os.path.join(d, "U")
        if not os.path.exists(f):
            continue
        u = readU(f)
        if not isinstance(u, np.ndarray):
            continue
        u = u.reshape(nz, ny, nx)[:, :, i0:i1].mean(axis=(0, 2))
        out.append((tv, float(np.dot(u[wet], basis)/np.dot(basis, basis))))
    out.sort()
    return s, out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--tag", default="")
    p.add_argument("--tol", type=float, default=0.03)
    args = p.parse_args()

    s, amp = amplitudes(args.case)
    nu, h = float(s["nu"]), float(s["h"])
    rate = nu*(math.pi/h)**2
    ok = len(amp) >= 3
    worst = 0.0
    lines = []
    for t, a in amp:
        exact = amp[0][1]*math.exp(-rate*t)
        err = abs(a - exact)/amp[0][1]
        worst = max(worst, err)
        lines.append("t %.4g A/A0 %.4f exact %.4f" % (t, a/amp[0][1],
                                                     exact/amp[0][1]))
    ok = ok and worst <= args.tol
    name = "viscosity.decay" + ("." + args.tag if args.tag else "")
    print("%s: %s largest error %.4f of A0 (limit %g) over %d times;"
          " decay time %.4g s; %s"
          % ("PASS" if ok else "FAIL", name, worst, args.tol, len(amp),
             1/rate, "; ".join(lines[-2:])))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
