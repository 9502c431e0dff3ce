#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Incident and reflected waves behind the Beji & Battjes bar (flat bed,
h = 0.4 m, x > 17 m), harmonics 1-3 of T = 2.02 s, each taken as a free
wave of its own frequency (waveAnalysis.incident_reflected):

  1. the run's line of gauges (its function object `gaugesBehind`,
     17.5-22 m, a quarter of a metre apart, over 1.2 first-harmonic wave
     lengths), over 25-39 s: the reference answer for the run;
  2. the run at the experiment's gauges 9-11 (17.3, 19.0, 21.0 m, its
     gauge function object `gauges`) over the data's own window (33-39 s):
     the estimate the data allow, on a field whose answer (1) is known;
  3. the measured series (gauges 9-11, shared/cases/data/beji-battjes),
     the same way.

The pairs 9-10 and 10-11 are 0.45 and 0.54 first-harmonic wave lengths
apart, near the half wave length where two gauges cannot tell the waves
apart (the condition number is printed); 9-11, 0.99 of one, is not used
as a pair.

    reflection.py RUN DATA_DIR
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import submergedBar as sb  # noqa: E402
import waveAnalysis as wa  # noqa: E402

OMEGA, DEPTH = sb.OMEGA, sb.DEPTH
GAUGES = {n: sb.GAUGE_X[n - 1] for n in (9, 10, 11)}   # behind the bar
NHARM = 3
RUN_WINDOW = (25.0, 39.0)                # settled waves, before the data end
# The data's common window: the digitised series cover 33.04-38.93 s, 2.8
# periods, so the fits there are not cut to whole periods; the records are
# put on one time base of this many points (linear interpolation)
DATA_POINTS = 2000


def read_data(folder):
    """The measured gauges 9-11 (submergedBar.read_data) on one time base"""
    series = {n: v for n, v in sb.read_data(folder).items() if n in GAUGES}
    t0 = max(s[0][0] for s in series.values())
    t1 = min(s[0][-1] for s in series.values())
    t = np.linspace(t0, t1, DATA_POINTS)
    return t, {n: np.interp(t, *series[n]) for n in GAUGES}


def separate(t, eta, x, t0, t1, whole_periods=True):
    return [wa.incident_reflected(t, eta, x, OMEGA, wa.wavenumber(n * OMEGA, DEPTH),
                                  t0, t1, n=n, nharm=NHARM,
                                  whole_periods=whole_periods)
            for n in range(1, NHARM + 1)]


def row(label, res):
    cells = ["%.2f / %.3f" % (1e3 * r["a_I"], r["K_r"]) for r in res]
    misfit = max(r["misfit"] for r in res)
    cond = max(r["cond"] for r in res)
    return "| %s | %s | %.3f | %.1f |" % (label, " | ".join(cells), misfit, cond)


def gauge_sets(t, series):
    """Separations by the pairs 9-10, 10-11 and by all three gauges, over
    the whole of t (not cut to whole periods)"""
    rows = []
    for name, ns in (("9-10", (9, 10)), ("10-11", (10, 11)), ("9-11 (three)", (9, 10, 11))):
        eta = np.column_stack([series[n] for n in ns])
        x = [GAUGES[n] for n in ns]
        rows.append((name, separate(t, eta, x, None, None, whole_periods=False)))
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run, data_dir = sys.argv[1:]

    t, eta, pos = wa.read_gauges(os.path.join(run, "postProcessing", "gaugesBehind"))
    line = separate(t, eta, pos[:, 0], *RUN_WINDOW)

    tr, runGauges = sb.read_pic(run)
    td, data = read_data(data_dir)
    # the run over a window as long as the data's, at its end (the run's
    # time origin is not the experiment's)
    window = td[-1] - td[0]
    sel = (tr >= RUN_WINDOW[1] - window) & (tr <= RUN_WINDOW[1])
    run_sets = gauge_sets(tr[sel], {n: runGauges[n][sel] for n in GAUGES})
    data_sets = gauge_sets(td, data)

    print("Incident amplitude (mm) / reflection coefficient of each harmonic "
          "behind the bar; misfit and condition number the worst of the three.")
    print()
    print("| gauges | harmonic 1 | harmonic 2 | harmonic 3 | misfit | condition |")
    print("|---|---|---|---|---|---|")
    print(row("run: %d gauges %.2f-%.2f m, %g-%g s" % (
        len(pos), pos[:, 0].min(), pos[:, 0].max(), *RUN_WINDOW), line))
    for name, res in run_sets:
        print(row("run: gauges %s, last %.1f s" % (name, window), res))
    for name, res in data_sets:
        print(row("data: gauges %s, %.2f-%.2f s" % (name, td[0], td[-1]), res))
    print()
    a1 = {n: wa.harmonic_fit(td, data[n], OMEGA, nharm=NHARM, whole_periods=False)["amp"][0]
          for n in GAUGES}
    print("Data, first harmonic at gauges 9, 10, 11: %s mm; the run's incident "
          "first harmonic (its gauge line) over the data's incident estimates "
          "(pairs 9-10, 10-11, three gauges): %s" % (
              ", ".join("%.2f" % (1e3 * a1[n]) for n in GAUGES),
              ", ".join("%.3f" % (line[0]["a_I"] / res[0]["a_I"]) for _, res in data_sets)))


if __name__ == "__main__":
    main()
