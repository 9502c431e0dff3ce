#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Assertions on the wave-tank regression runs; prints PASS:/FAIL: lines.

    checks.py paddle CASE --H --T --h --position [--nWaves N] [--theory linear|secondOrder]
    checks.py sloshing CASE --h --L --a
    checks.py absorption CASE_WITH CASE_WITHOUT --T
    checks.py flume CASE --H --T --h --x0 --gauge N --tolH --tolT
    checks.py solitary CASE --A --h
    checks.py propagation CASE --H --T --h --x0 --absorber X
"""

import argparse
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "validation", "scripts"))
import waveAnalysis as wa  # noqa: E402
import solitaryWave  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testCheck import check, failed  # noqa: E402


def read_table(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    return np.array(rows, dtype=float)


def paddle(args):
    data = read_table(os.path.join(args.case, "postProcessing", "paddle", "0", "paddle.dat"))
    t, X, U = data[:, 0], data[:, 1], data[:, 2]
    omega = 2 * np.pi / args.T
    k = wa.wavenumber(omega, args.h)
    S = wa.piston_stroke(args.H, k, args.h)
    # Independent evaluation of seed eqs. 6-8: X = (S/2) sin(wt) times the ramp
    def Xtheory(tt):
        if args.theory == "secondOrder":
            S0, e2 = wa.madsen_second_order(args.H, k, args.h)
            X0 = 0.5 * S0 * np.sin(omega * tt) + e2 * np.sin(2 * omega * tt)
        else:
            X0 = 0.5 * S * np.sin(omega * tt)
        return wa.ramp(tt, args.T, n_waves=args.nWaves) * X0
    err = np.max(np.abs(X - Xtheory(t))) / (0.5 * S)
    check("paddle.displacement", err < 1e-6,
          "max |X - X_theory| = %.2e of the stroke amplitude %.5f m over %d steps (limit 1e-6)"
          % (err, 0.5 * S, len(t)))
    # The face velocity of a step is its displacement over dt (volume swept
    # = volume pushed) ...
    tp = np.concatenate([[0.0], t])
    dX = np.diff(np.concatenate([[0.0], X]))
    dt = np.diff(tp)
    uerr = np.max(np.abs(U - dX / dt)) / (0.5 * S * omega)
    check("paddle.velocity", uerr < 1e-6,
          "paddle face velocity = step displacement / dt within %.2e of w S/2 (limit 1e-6)" % uerr)
    # ... which is the velocity of the motion at mid-step, to O(dt^2)
    tm = 0.5 * (tp[1:] + tp[:-1])
    eps = 1e-7
    Umid = (Xtheory(tm + eps) - Xtheory(tm - eps)) / (2 * eps)
    kinks = np.zeros_like(tm, dtype=bool)
    for tk in (args.T, (args.nWaves or 0) * args.T, ((args.nWaves or 0) + 1) * args.T):
        kinks |= (tp[:-1] <= tk) & (tk <= tp[1:])    # ramp corners inside a step
    verr = np.max(np.abs(U - Umid)[~kinks]) / (0.5 * S * omega)
    lim = 0.5 * (omega * dt.max()) ** 2
    check("paddle.velocityTheory", verr < lim,
          "paddle velocity within %.2e of w S/2 of the theory at mid-step (limit (w dt)^2/2 = %.2e)"
          % (verr, lim))
    if args.nWaves:
        tEnd = (args.nWaves + 1) * args.T
        rest = t > tEnd + 1e-9
        check("paddle.stopsAfterRamp", rest.any() and np.max(np.abs(X[rest])) < 1e-12,
              "paddle at rest after (nWaves + 1) T = %.3f s (max |X| %.1e)"
              % (tEnd, np.max(np.abs(X[rest])) if rest.any() else -1))


def sloshing(args):
    t, eta, pos = wa.read_gauges(os.path.join(args.case, "postProcessing", "gauges"))
    e = eta[:, 0]
    k = np.pi / args.L
    omega = np.sqrt(9.81 * k * np.tanh(k * args.h))
    T = 2 * np.pi / omega
    n = "sloshing" + args.tag
    check(n + ".gaugeStart", abs(e[0] / args.a - 1) < 0.05,
          "gauge at the wall reads %.5f m at the first step, initial amplitude %.3f m (limit 5%%)"
          % (e[0], args.a))
    # Period of the mode from a harmonic fit over the whole record (zero
    # crossings of single periods are too noisy)
    Tn = 2 * np.pi / wa.fit_frequency(t, e, omega, t[0], t[-1], 1)["omega"]
    check(n + ".period", abs(Tn / T - 1) < 0.02,
          "standing-wave period %.4f s against linear theory %.4f s (%.2f%%, limit 2%%)"
          % (Tn, T, 100 * (Tn / T - 1)))
    last = (t > t[-1] - T)
    amp = 0.5 * (e[last].max() - e[last].min())
    check(n + ".amplitude", amp > 0.8 * args.a,
          "amplitude over the last period %.5f m = %.0f%% of the initial %.3f m (limit > 80%%)"
          % (amp, 100 * amp / args.a, args.a))
    # Physical damping is nil here (viscous decay 2 nu k^2 T = 1e-5 per
    # period): what the scheme loses or gains per period must stay below
    # 1.5%. The per-period fits scatter by about 1-3% at this one-cell
    # amplitude, the fitted rate over 4-10 periods by a few tenths of a
    # percent (0.0% fixed step, 0.6-0.9% Courant-controlled). Before the
    # time-centred kick and the kernel-inverted level set this tank lost
    # 2.3% per period with either a fixed or a Courant-controlled step.
    amps, rate = wa.amplitude_decay(t, e, omega)
    check(n + ".decay", abs(rate) < 0.015,
          "amplitude per period %s m: %.2f%% lost per period (limit 1.5%%)"
          % (" ".join("%.4f" % a for a in amps), 100 * rate))
    # Both gauges see the same mode in antiphase
    check(n + ".antiphase", np.corrcoef(eta[:, 0], eta[:, 1])[0, 1] < -0.9,
          "correlation of the two end gauges %.3f (limit < -0.9)" % np.corrcoef(eta[:, 0], eta[:, 1])[0, 1])


def absorption(args):
    def last_amp(case):
        t, eta, _ = wa.read_gauges(os.path.join(case, "postProcessing", "gauges"))
        m = t > t[-1] - args.T
        return 0.5 * (eta[m, 0].max() - eta[m, 0].min())
    a1 = last_amp(args.caseWith)
    a0 = last_amp(args.caseWithout)
    check("relaxation%s.removesWave" % args.tag, a1 < 0.2 * a0,
          "amplitude after %.0f periods with the zone %.5f m, without %.5f m (ratio %.3f, limit 0.2)"
          % (args.periods, a1, a0, a1 / a0, ))


def flume(args):
    t, eta, pos = wa.read_gauges(os.path.join(args.case, "postProcessing", "gauges"))
    omega = 2 * np.pi / args.T
    k = wa.wavenumber(omega, args.h)
    x = pos[args.gauge][0] - args.x0
    cg = wa.group_velocity(omega, k, args.h)
    t0 = x / cg + 2 * args.T
    s = wa.wave_stats(t, eta[:, args.gauge], t0, t[-1], T_expected=args.T)
    Hm = s["H1_fit"] if "H1_fit" in s else s["H"]
    print("# wave stats at x - x0 = %.3f m, window %.2f-%.2f s: %s" % (
        x, t0, t[-1], {k: v for k, v in s.items() if np.isscalar(v)}))
    if "phase1_at_T" in s:
        print("# phase of the first harmonic against linear theory: %.1f deg (reported)"
              % np.degrees(wa.phase_vs_linear(s["phase1_at_T"], x, k)))
    # First-harmonic height at the paddle's period, and the fitted period,
    # over the whole periods after the front has passed
    Herr = s["H1_at_T"] / args.H - 1
    check("flume.waveHeight", abs(Herr) < args.tolH,
          "first-harmonic wave height %.4f m against H = %.3f m (%.1f%%, limit %.0f%%) over %.2f-%.2f s"
          % (s["H1_at_T"], args.H, 100 * Herr, 100 * args.tolH, s["fit_t0"], s["fit_t1"]))
    Terr = s["T_fit"] / args.T - 1
    check("flume.period", abs(Terr) < args.tolT,
          "fitted period %.4f s against %.4f s (%.2f%%, limit %.1f%%)"
          % (s["T_fit"], args.T, 100 * Terr, 100 * args.tolT))

    # Particles the paddle overtakes each step (paddle.dat, column pushed),
    # mean over the last two periods. The fluid moves with the paddle, so
    # only the interpolation near its face lets a few through: 0.3 per step
    # with FLIP, 2 with APIC, of about 440 in a column. When they were put
    # on the face they piled up in a layer that grew with every stroke (at
    # 12-16 s here 34 per step with FLIP and 113 with APIC, over 100 at
    # 40 s in the 45 m tank) and took the water level down with it.
    pad = np.loadtxt(os.path.join(args.case, "postProcessing", "paddle", "0",
                                  "paddle.dat"), comments="#")
    last = pad[pad[:, 0] >= pad[-1, 0] - 2 * args.T]
    pushed = last[:, 3].mean()
    check("flume.paddleFaceLayer", pushed < args.maxPushed,
          "particles overtaken by the paddle: %.2f per step over the last two periods "
          "(largest %d; limit %.1f)" % (pushed, last[:, 3].max(), args.maxPushed))


def solitary(args):
    """A solitary wave's speed against Fenton's (1972) for the crest height
    the gauges measure, and that height against the paddle's A."""
    # gauges 3-9 of the case's nine (x = 3-9 m): the first two see the
    # wave still forming from Goring's first-order path
    first, last = 3, 9
    c, a, cf, x, times, heights = solitaryWave.speed(args.case, args.h, first, last)
    sel = slice(first - 1, last)
    for xi, ti, hi in zip(x, times, heights):
        print("# gauge x %.1f m: crest at %.4f s, height %.5f m" % (xi, ti, hi))
    # Over gauges 3-9 (6 m, 5.5 s) the wave runs within 0.4% of Fenton's
    # speed on these 0.04 x 0.01 m cells and on 0.02 x 0.005 m
    # (2026-12-24). 1% is 0.055 s over the 6 m, half the lag of picinFoam's
    # crest at the Beji & Battjes bar's gauge 7: a solver whose crests run
    # that much slow or fast at A/h = 0.2 fails. At A/h = 0.2 a 1% speed is
    # the speed of a 20% different crest, so the check is on the wave's
    # nonlinear speed, not on its height.
    err = c / cf - 1
    check("solitary.speed", abs(err) < args.tolSpeed,
          "crest speed %.4f m/s over x = %.0f-%.0f m against Fenton's %.4f m/s for "
          "the crest height there, %.4f m (%+.2f%%, limit %.0f%%)"
          % (c, x[sel][0], x[sel][-1], cf, a, 100 * err, 100 * args.tolSpeed))
    # Crest heights 0.0187-0.0206 m at the 2 cells per height of these
    # cells: Goring's first-order path makes a wave within 7% of A that
    # neither grows nor decays beyond the cells' scatter; 10% of A is
    # 1 mm, a tenth of a cell
    dev = np.abs(heights[sel] / args.A - 1).max()
    check("solitary.height", dev < args.tolHeight,
          "crest heights %.4f-%.4f m at x = %.0f-%.0f m against the paddle's A = %.3f m "
          "(largest deviation %.1f%%, limit %.0f%%)"
          % (heights[sel].min(), heights[sel].max(), x[sel][0], x[sel][-1], args.A, 100 * dev,
             100 * args.tolHeight))


def propagation(args):
    """The first harmonic at the first gauge against linear wavemaker
    theory, and its loss to the second, in the periods after each gauge's
    front and before the absorber's reflection reaches it."""
    t, eta, pos = wa.read_gauges(os.path.join(args.case, "postProcessing", "gauges"))
    omega = 2 * np.pi / args.T
    k = wa.wavenumber(omega, args.h)
    cg = wa.group_velocity(omega, k, args.h)
    H1 = []
    for n in (0, 1):
        x = pos[n][0]
        t0 = wa._default_t0(x, args.x0, omega, k, args.h, 1)
        t1 = t0 + args.periods * args.T
        # The front reflected at the absorber's start, ramp included
        tBack = (2 * args.absorber - args.x0 - x) / cg + 2 * args.T
        if t1 > min(tBack, t[-1]):
            check("propagation.window", False,
                  "gauge %d: window %.2f-%.2f s beyond the record or the "
                  "reflection's arrival %.2f s" % (n, t0, t1, tBack))
            return
        H1.append(wa.wave_stats(t, eta[:, n], t0, t1, T_expected=args.T)["H1_at_T"])
    err = H1[0] / args.H - 1
    check("propagation.height", abs(err) < args.tolH,
          "first harmonic at x = %g m %.4f m against H = %.3f m (%.1f%%, limit %.0f%%)"
          % (pos[0][0], H1[0], args.H, 100 * err, 100 * args.tolH))
    loss = 1 - H1[1] / H1[0]
    check("propagation.loss", loss < args.maxLoss,
          "first harmonic lost from x = %g to %g m (%.1f wavelengths): %.2f%% (limit %.1f%%)"
          % (pos[0][0], pos[1][0], (pos[1][0] - pos[0][0]) * k / (2 * np.pi),
             100 * loss, 100 * args.maxLoss))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("paddle"); p.add_argument("case")
    for a in ("--H", "--T", "--h"):
        p.add_argument(a, type=float, required=True)
    p.add_argument("--nWaves", type=int, default=None)
    p.add_argument("--theory", default="linear")
    p.set_defaults(func=paddle)
    p = sub.add_parser("sloshing"); p.add_argument("case")
    for a in ("--h", "--L", "--a"):
        p.add_argument(a, type=float, required=True)
    p.add_argument("--tag", default="", help="suffix of the check names")
    p.set_defaults(func=sloshing)
    p = sub.add_parser("absorption"); p.add_argument("caseWith"); p.add_argument("caseWithout")
    p.add_argument("--T", type=float, required=True); p.add_argument("--periods", type=float, default=5)
    p.add_argument("--tag", default="", help="suffix of the check names")
    p.set_defaults(func=absorption)
    p = sub.add_parser("flume"); p.add_argument("case")
    for a in ("--H", "--T", "--h", "--x0"):
        p.add_argument(a, type=float, required=True)
    p.add_argument("--gauge", type=int, default=0)
    p.add_argument("--tolH", type=float, default=0.05)
    p.add_argument("--tolT", type=float, default=0.01)
    p.add_argument("--maxPushed", type=float, default=10)
    p.set_defaults(func=flume)
    p = sub.add_parser("propagation"); p.add_argument("case")
    for a in ("--H", "--T", "--h", "--x0", "--absorber"):
        p.add_argument(a, type=float, required=True)
    p.add_argument("--periods", type=float, default=3)
    p.add_argument("--tolH", type=float, default=0.04)
    p.add_argument("--maxLoss", type=float, default=0.035)
    p.set_defaults(func=propagation)
    p = sub.add_parser("solitary"); p.add_argument("case")
    for a in ("--A", "--h"):
        p.add_argument(a, type=float, required=True)
    p.add_argument("--tolSpeed", type=float, default=0.01)
    p.add_argument("--tolHeight", type=float, default=0.10)
    p.set_defaults(func=solitary)
    args = ap.parse_args()
    try:
        args.func(args)
    except Exception as e:
        check(args.cmd + ".error", False, "%s: %s" % (type(e).__name__, e))
    return 1 if failed() else 0


if __name__ == "__main__":
    sys.exit(main())
