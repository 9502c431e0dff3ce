#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Amplitude decay of the standing wave: the first harmonic at the mode's
frequency fitted over each whole period at the two end walls (antinodes, in
phase), and the exponential decay rate per period of those amplitudes.

    decay.py CASE [CASE ...]     prints one line per case
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import waveAnalysis as wa  # noqa: E402

OMEGA = 3.833          # k = 2 pi/4.1907 m at h = 2.5 m
A0 = 0.05


def main():
    T = 2 * math.pi / OMEGA
    for case in sys.argv[1:]:
        t, eta, _ = wa.read_gauges(os.path.join(case, "postProcessing", "gauges"))
        e = 0.5 * (eta[:, 0] + eta[:, 2])
        amps = []
        for p in range(int(t[-1] / T + 1e-9)):
            m = (t >= p * T) & (t < (p + 1) * T)
            M = np.c_[np.cos(OMEGA * t[m]), np.sin(OMEGA * t[m]), np.ones(m.sum())]
            c = np.linalg.lstsq(M, e[m], rcond=None)[0]
            amps.append(math.hypot(c[0], c[1]))
        amps = np.array(amps)
        rate = -np.polyfit(np.arange(len(amps)), np.log(amps), 1)[0]
        steps = sum(1 for line in open(os.path.join(case, "log.picinFoam"))
                    if line.startswith("Time = "))
        print("%-22s steps %5d  a/a0 per period %s  decay %.2f%% per period"
              % (os.path.basename(case.rstrip("/")), steps,
                 " ".join("%.3f" % (a / A0) for a in amps), 100 * rate))


if __name__ == "__main__":
    main()
