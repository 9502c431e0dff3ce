#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A solitary wave from a piston paddle, and its speed against theory.

    solitaryWave.py paddle --A A --h h --out FILE [--tc 1.5] [--end 12]
        the paddle's displacement X(t) as an OpenFOAM table ((t X) ...),
        for pistonWaveMaker's theory timeSeries (displacement tableFile)
    solitaryWave.py speed CASE --h h [--gauges 3-9]
        the crest's arrival time and height at each gauge of the case's
        postProcessing/gauges (waveGauges), the crest's speed over the
        gauges chosen (a straight line through the arrival times) and
        Fenton's speed for the mean crest height there

The paddle follows Goring's (1978) method: its velocity is the depth-mean
velocity under the wave of first-order (Boussinesq) form,
    dX/dt = c eta(X, t)/(h + eta(X, t)),
    eta(x, t) = A sech^2(kappa (x - c (t - tc))),  kappa = sqrt(3 A/(4 h^3)),
    c = sqrt(g (h + A)),
integrated by RK4; the crest passes the paddle's rest position at t = tc.
The speed of the wave that forms, against its height, is the third-order
series of Grimshaw (1971) and Fenton (1972, J. Fluid Mech. 53, 257-271),
    c/sqrt(g h) = 1 + e/2 - 3 e^2/20 + 3 e^3/56,  e = A/h,
whose next term (Fenton's -309 e^4/5600) is 9e-5 at e = 0.2.
"""

import argparse
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from waveAnalysis import read_gauges  # noqa: E402

G = 9.81

# The paddle's path is integrated on this step (s) and written at every
# WRITE_EVERY-th point: 0.002 s between table points, a hundredth of the
# solitary wave's passage at the tests' A/h = 0.2
STEP = 0.0005
WRITE_EVERY = 4

# The crest's time and height are a parabola's through the samples within
# this half-width (s) of the largest: some 10 gauge samples at the tests'
# time steps, well inside the crest (its width 2/(kappa c), about 0.5 s)
CREST_HALF_WIDTH = 0.1


def fenton_speed(a, h):
    """Solitary wave speed (m/s) for crest height a over depth h."""
    e = a / h
    return np.sqrt(G * h) * (1 + e / 2 - 3 * e ** 2 / 20 + 3 * e ** 3 / 56)


def goring_trajectory(a, h, tc=1.5, end=12.0):
    """Times and paddle displacements of Goring's solitary-wave paddle."""
    c = np.sqrt(G * (h + a))
    kappa = np.sqrt(3 * a / (4 * h ** 3))

    def velocity(x, t):
        eta = a / np.cosh(kappa * (x - c * (t - tc))) ** 2
        return c * eta / (h + eta)

    t = np.arange(0, end + STEP / 2, STEP)
    x = np.zeros_like(t)
    for i in range(1, len(t)):
        x0, t0 = x[i - 1], t[i - 1]
        k1 = velocity(x0, t0)
        k2 = velocity(x0 + STEP / 2 * k1, t0 + STEP / 2)
        k3 = velocity(x0 + STEP / 2 * k2, t0 + STEP / 2)
        k4 = velocity(x0 + STEP * k3, t0 + STEP)
        x[i] = x0 + STEP / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return t[::WRITE_EVERY], x[::WRITE_EVERY]


def write_table(path, t, x):
    with open(path, "w") as out:
        out.write("// Goring's (1978) solitary-wave paddle: (time displacement)\n(\n")
        for ti, xi in zip(t, x):
            out.write("(%.4f %.9e)\n" % (ti, xi))
        out.write(")\n")


def crests(t, eta):
    """Arrival time and height of each gauge's largest crest."""
    times, heights = [], []
    for j in range(eta.shape[1]):
        e = eta[:, j]
        i = int(np.argmax(e))
        m = np.abs(t - t[i]) < CREST_HALF_WIDTH
        p = np.polyfit(t[m] - t[i], e[m], 2)
        dt = -p[1] / (2 * p[0])
        times.append(t[i] + dt)
        heights.append(np.polyval(p, dt))
    return np.array(times), np.array(heights)


def speed(case, h, first, last):
    """The crest's speed over gauges first-last (1-based), its mean height
    there, Fenton's speed for that height, and each gauge's x, arrival
    and height."""
    t, eta, positions = read_gauges(os.path.join(case, "postProcessing", "gauges"))
    x = positions[:, 0]
    times, heights = crests(t, eta)
    sel = slice(first - 1, last)
    slope = np.polyfit(x[sel], times[sel], 1)[0]
    a = heights[sel].mean()
    return 1 / slope, a, fenton_speed(a, h), x, times, heights


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("paddle")
    p.add_argument("--A", type=float, required=True)
    p.add_argument("--h", type=float, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--tc", type=float, default=1.5)
    p.add_argument("--end", type=float, default=12.0)
    p = sub.add_parser("speed")
    p.add_argument("case")
    p.add_argument("--h", type=float, required=True)
    p.add_argument("--gauges", default="3-9")
    args = ap.parse_args()
    if args.cmd == "paddle":
        t, x = goring_trajectory(args.A, args.h, args.tc, args.end)
        write_table(args.out, t, x)
        print("stroke %.4f m" % x[-1])
        return
    first, last = (int(s) for s in args.gauges.split("-"))
    c, a, cf, x, times, heights = speed(args.case, args.h, first, last)
    for xi, ti, hi in zip(x, times, heights):
        print("gauge x %.3f m: crest at %.4f s, height %.5f m" % (xi, ti, hi))
    print("speed %.5f m/s over gauges %d-%d, crest height %.5f m, Fenton %.5f m/s, "
          "error %+.3f%%" % (c, first, last, a, cf, 100 * (c / cf - 1)))


if __name__ == "__main__":
    main()
