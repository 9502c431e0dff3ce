#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Amplitude decay of the standing wave: the first harmonic at the mode's
frequency fitted over each whole period at the two end walls (antinodes, in
phase), and the exponential decay rate per period of those amplitudes.

    decay.py CASE [CASE ...]     prints one line per case
"""
import os
import sys


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import waveAnalysis as wa  # noqa: E402

OMEGA = 3.833          # k = 2 pi/4.1907 m at h = 2.5 m
A0 = 0.05


def main():
    for case in sys.argv[1:]:
        t, eta, _ = wa.read_gauges(os.path.join(case, "postProcessing", "gauges"))
        e = 0.5 * (eta[:, 0] + eta[:, 2])
        amps, rate = wa.amplitude_decay(t, e, OMEGA)
        steps = sum(1 for line in open(os.path.join(case, "log.picinFoam"))
                    if line.startswith("Time = "))
        print("%-22s steps %5d  a/a0 per period %s  decay %.2f%% per period"
              % (os.path.basename(case.rstrip("/")), steps,
                 " ".join("%.3f" % (a / A0) for a in amps), 100 * rate))


if __name__ == "__main__":
    main()
