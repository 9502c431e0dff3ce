#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Period and decay of the standing waves of validation/submergedBar/
Alldispersion: the mean of the two end gauges (antinodes, in phase), its
frequency fitted within 5% of linear theory's, and the amplitude of each
whole period of that frequency.

    dispersion.py DEPTH CASE [CASE ...]    one line per case; each CASE's
                                           name is <harmonic>_<cells>, its
                                           file `length` the wave length
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import waveAnalysis as wa  # noqa: E402

G = 9.81


def main():
    depth = float(sys.argv[1])
    print("| case | wave length (m) | kh | period, linear theory (s) | period (s) "
          "| against theory | amplitude over the last period / first |")
    print("|---|---|---|---|---|---|---|")
    for case in sys.argv[2:]:
        L = float(open(os.path.join(case, "length")).read())
        k = 2 * math.pi / L
        w0 = math.sqrt(G * k * math.tanh(k * depth))
        t, eta, _ = wa.read_gauges(os.path.join(case, "postProcessing", "gauges"))
        e = 0.5 * (eta[:, 0] + eta[:, 2])
        w = wa.fit_frequency(t, e, w0)["omega"]
        amps, _ = wa.amplitude_decay(t, e, w)
        print("| %s | %.3f | %.3f | %.4f | %.4f | %+.2f%% | %.3f |" % (
            os.path.basename(case.rstrip("/")), L, k * depth, 2 * math.pi / w0,
            2 * math.pi / w, 100 * (w0 / w - 1), amps[-1] / amps[0]))


if __name__ == "__main__":
    main()
