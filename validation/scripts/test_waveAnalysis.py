#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Self-tests of waveAnalysis.py and waveInterFoamGauges.py, and of the
solitary-wave and Beji & Battjes scripts (solitaryWave.py, submergedBar.py),
on synthetic signals with known answers.

    /usr/bin/python3 validation/scripts/test_waveAnalysis.py

Prints one line per check, "PASS: name details" or "FAIL: name details",
and exits non-zero if any check failed. The synthetic records are sampled
at random, non-uniform time steps (as a variable-Courant run writes them).
Appendix A set-up throughout: h = 2.5 m, omega = 3.833 rad/s, H = 0.1 m.
"""

import math
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import waveAnalysis as wa  # noqa: E402
import waveInterFoamGauges as wig  # noqa: E402

H, OMEGA, DEPTH = 0.1, 3.833, 2.5
T = 2 * math.pi / OMEGA
K = wa.wavenumber(OMEGA, DEPTH)
L = 2 * math.pi / K

nfail = 0


def check(name, ok, details=""):
    global nfail
    print("%s: %s %s" % ("PASS" if ok else "FAIL", name, details))
    if not ok:
        nfail += 1


def nonuniform_times(t_end, dt_min, dt_max, seed):
    rng = np.random.default_rng(seed)
    dts = rng.uniform(dt_min, dt_max, int(2 * t_end / dt_min) + 10)
    t = np.cumsum(dts)
    return t[t <= t_end]


def test_theory():
    # dispersion residual over a wide kh range
    om = np.linspace(0.2, 20, 50)
    for h in (0.05, 0.5, 2.5, 50):
        k = wa.wavenumber(om, h)
        res = np.max(np.abs(9.81 * k * np.tanh(k * h) - om ** 2) / om ** 2)
        check("dispersion_residual h=%g" % h, res < 1e-12,
              "max rel residual %.1e" % res)
    hL, HL = DEPTH / L, H / L
    check("appendixA_h_over_L", abs(hL - 0.596) < 0.001,
          "h/L %.4f (seed 0.596), H/L %.4f (seed 0.024), L %.4f m"
          % (hL, HL, L))
    check("appendixA_H_over_L", abs(HL - 0.024) < 0.0005, "%.5f" % HL)
    # Biesel transfer: two forms agree, shallow and deep limits
    kh = np.linspace(0.01, 6, 100)
    c1 = wa.piston_transfer(kh, 1.0)
    c2 = 4 * np.sinh(kh) ** 2 / (2 * kh + np.sinh(2 * kh))
    check("biesel_seed_eq7", np.max(np.abs(c1 - c2)) < 1e-12,
          "max diff %.1e" % np.max(np.abs(c1 - c2)))
    check("biesel_shallow_limit",
          abs(wa.piston_transfer(0.01, 1.0) / 0.01 - 1) < 1e-3,
          "H/S/kh at kh=0.01: %.6f" % (wa.piston_transfer(0.01, 1.0) / 0.01))
    check("biesel_deep_limit", abs(wa.piston_transfer(20.0, 1.0) - 2) < 1e-6,
          "H/S at kh=20: %.8f" % wa.piston_transfer(20.0, 1.0))
    S = wa.piston_stroke(H, K, DEPTH)
    check("piston_stroke_appendixA",
          abs(S * wa.piston_transfer(K, DEPTH) - H) < 1e-15,
          "S = %.5f m for H = %g m (kh %.3f)" % (S, H, K * DEPTH))
    # linear_eta at the paddle is in phase with the paddle velocity
    t = np.linspace(0, 3 * T, 301)
    e = wa.linear_eta(0.0, t, H, OMEGA, K)
    u = np.cos(OMEGA * t)   # paddle velocity shape, X = S/2 sin(wt)
    check("linear_eta_at_paddle",
          np.max(np.abs(e - 0.5 * H * u)) < 1e-15,
          "eta(x0,t) = H/2 cos(wt)")
    # progressive: crest at x at t = k x/omega
    x = 7.3
    check("linear_eta_progressive",
          abs(wa.linear_eta(x, K * x / OMEGA, H, OMEGA, K) - H / 2) < 1e-15,
          "crest at t = kx/w")
    # ramp at the retarded time
    cg = wa.group_velocity(OMEGA, K, DEPTH)
    x = 3 * DEPTH
    ta = x / cg
    er = wa.linear_eta_ramped(x, np.array([0.5 * ta, ta + 0.5 * T,
                                           ta + 1.5 * T]),
                              H, OMEGA, K, DEPTH)
    el = wa.linear_eta(x, np.array([0.5 * ta, ta + 0.5 * T, ta + 1.5 * T]),
                       H, OMEGA, K)
    ok = (er[0] == 0 and abs(er[1] - 0.5 * el[1]) < 1e-15
          and abs(er[2] - el[2]) < 1e-15)
    check("linear_eta_ramped", ok,
          "0 before x/c_g = %.3f s, half-way at +T/2, full after +T" % ta)
    S0, e2 = wa.madsen_second_order(H, K, DEPTH)
    check("madsen_S0", abs(S0 - S) < 1e-15, "S0 %.5f e2 %.2e" % (S0, e2))


def test_gauge_file(tmp):
    p = os.path.join(tmp, "g.dat")
    with open(p, "w") as f:
        f.write("# Wave gauges: surface elevation (m) above the still water "
                "level 2.5\n# Gauge 0 (7.5 1.25 0.0125)\n"
                "# Gauge 1 (7.9 1.25 0.0125)\n"
                "# Time           gauge0          gauge1\n"
                "0.0125\t0.000123\t-0.00002\n"
                "0.025   0.0002   0.0001\n"
                "0.0375\t0.0003 0.0002\n"
                "0.03    0.0005   0.0004\n"      # restart from t = 0.03
                "0.04    0.0006   0.0005\n"
                "0.05    0.0007\n")               # truncated last line
    t, eta, pos, meta = wa.read_gauges(p, return_meta=True)
    ok = (np.allclose(t, [0.0125, 0.025, 0.03, 0.04])
          and eta.shape == (4, 2) and abs(eta[2, 1] - 0.0004) < 1e-15
          and np.allclose(pos, [[7.5, 1.25, 0.0125], [7.9, 1.25, 0.0125]])
          and meta["swl"] == 2.5)
    check("read_gauges_format", ok,
          "tabs/blanks, restart segment wins, truncated line dropped; "
          "t = %s" % t)
    # picinFoam waveGauges header (src/picinFunctionObjects/waveGauges),
    # restarted run: postProcessing/NAME/<startTime>/surfaceElevation.dat
    fo = os.path.join(tmp, "postProcessing", "gauges")
    for d, rows in (("0", "0.01\t0.001\t0.002\n0.02\t0.003\t0.004\n"
                          "0.03\t0.005\t0.006\n"),
                    ("0.025", "0.025\t0.007\t0.008\n0.035\t0.009\t0.01\n")):
        os.makedirs(os.path.join(fo, d))
        with open(os.path.join(fo, d, "surfaceElevation.dat"), "w") as f:
            f.write("# Wave gauges: surface elevation (m) above the still "
                    "water level\n"
                    "# Gauge 0 (7.5 0 0.0125) still water depth 2.5 (at "
                    "time 0)\n"
                    "# Gauge 1 (7.9 0 0.0125) still water depth 2.4875 (at "
                    "time 0)\n"
                    "# Vertical: z, floor of the grid at 0\n"
                    "# Time          \tgauge0         \tgauge1\n" + rows)
    t, eta, pos, meta = wa.read_gauges(fo, return_meta=True)
    ok = (np.allclose(t, [0.01, 0.02, 0.025, 0.035])
          and np.allclose(eta[:, 1], [0.002, 0.004, 0.008, 0.01])
          and np.allclose(pos[:, 0], [7.5, 7.9]) and meta["swl"] is None
          and np.allclose(meta["still_depth"], [2.5, 2.4875]))
    check("read_gauges_picinFoam_dir", ok,
          "waveGauges header, two start-time directories joined; t = %s"
          % t)
    q = os.path.join(tmp, "g2.dat")
    wa.write_gauges(q, t, eta, pos, 2.5)
    t2, e2, p2 = wa.read_gauges(q)
    check("write_read_roundtrip", np.allclose(t2, t) and np.allclose(e2, eta)
          and np.allclose(p2, pos))


def linear_record(x, phase, seed, t_end=60 * T, level=0.0):
    t = nonuniform_times(t_end, 0.004, 0.016, seed)
    return t, level + wa.linear_eta(x, t, H, OMEGA, K, 0.0, phase)


def test_linear_wave():
    x = 3 * DEPTH
    for phase_deg in (0.0, 25.0, -140.0):
        t, e = linear_record(x, math.radians(phase_deg), 1, level=7e-4)
        s = wa.wave_stats(t, e, 10 * T, 50 * T, T_expected=T)
        dphi = math.degrees(wa.phase_vs_linear(s["phase1_at_T"], x, K))
        eH = abs(s["H"] - H) / H
        eT = abs(s["T"] - T) / T
        eTf = abs(s["T_fit"] - T) / T
        eH1 = abs(s["H1_at_T"] - H) / H
        eP = abs(dphi - phase_deg) / 360.0
        check("linear_wave_H phase=%g" % phase_deg, eH < 1e-3,
              "zero-crossing H %.6f (rel err %.1e), %d waves"
              % (s["H"], eH, s["n_waves"]))
        check("linear_wave_T phase=%g" % phase_deg, eT < 1e-3 and eTf < 1e-3,
              "T %.6f (rel err %.1e), T_fit rel err %.1e" % (s["T"], eT, eTf))
        check("linear_wave_H1 phase=%g" % phase_deg, eH1 < 1e-3,
              "harmonic fit H1 rel err %.1e" % eH1)
        check("linear_wave_phase phase=%g" % phase_deg, eP < 1e-3,
              "phase vs linear %.4f deg (err %.1e of a period)"
              % (dphi, eP))
        check("linear_wave_mean phase=%g" % phase_deg,
              abs(s["mean_level"] - 7e-4) < 1e-4 * H
              and abs(s["a0_at_T"] - 7e-4) < 1e-4 * H,
              "mean %.3e a0 %.3e (true 7e-4)"
              % (s["mean_level"], s["a0_at_T"]))
    # a second harmonic (Stokes-like, a2 = 0.08 a1, phase-locked)
    t = nonuniform_times(60 * T, 0.004, 0.016, 2)
    a1, a2 = H / 2, 0.08 * H / 2
    e = a1 * np.cos(OMEGA * t - 0.3) + a2 * np.cos(2 * OMEGA * t - 0.6)
    s = wa.wave_stats(t, e, 10 * T, 50 * T, T_expected=T)
    ok = (abs(s["a1_at_T"] - a1) / a1 < 1e-3
          and abs(s["a2_at_T"] - a2) / a2 < 1e-3
          and abs(s["phase2_at_T"] - 0.6) < 1e-3)
    check("second_harmonic_fit", ok, "a1 %.6f a2 %.6f phase2 %.5f"
          % (s["a1_at_T"], s["a2_at_T"], s["phase2_at_T"]))
    # a period off the target: the fitted and zero-crossing periods see it
    t = nonuniform_times(60 * T, 0.004, 0.016, 3)
    e = 0.5 * H * np.cos(OMEGA / 1.008 * t)
    s = wa.wave_stats(t, e, 10 * T, 50 * T, T_expected=T)
    check("period_offset_detected",
          abs(s["T"] / T - 1.008) < 1e-4 and abs(s["T_fit"] / T - 1.008)
          < 1e-4, "T/T_target %.5f, T_fit/T_target %.5f (true 1.008)"
          % (s["T"] / T, s["T_fit"] / T))


def two_gauge_record(Kr, x1, dl, seed, noise=0.0005, eps_r=1.1):
    t = nonuniform_times(40 * T, 0.004, 0.016, seed)
    rng = np.random.default_rng(seed + 100)
    aI = H / 2

    def eta(x):
        e = aI * np.cos(K * x - OMEGA * t + 0.4) \
            + Kr * aI * np.cos(K * x + OMEGA * t + eps_r)
        # bound second harmonic travelling with the incident wave
        e = e + 0.05 * aI * np.cos(2 * (K * x - OMEGA * t + 0.4))
        return e + 2e-4 + noise * rng.standard_normal(len(t))
    return t, eta(x1), eta(x1 + dl)


def test_goda_suzuki():
    x1 = 20.0
    for Kr in (0.05, 0.01):
        for frac in (0.1, 0.25, 0.4):
            for eps_r in (1.1, -2.3):
                dl = frac * L
                t, e1, e2 = two_gauge_record(Kr, x1, dl, 7, eps_r=eps_r)
                r = wa.goda_suzuki(t, e1, e2, dl, OMEGA, K, 10 * T, 38 * T)
                err = abs(r["K_r"] - Kr)
                eI = abs(r["a_I"] - H / 2) / (H / 2)
                check("goda_suzuki Kr=%g dl/L=%g eps=%g" % (Kr, frac, eps_r),
                      err < 0.002 and eI < 0.005,
                      "Kr %.5f (err %.1e) aI %.5f (rel err %.1e), noise "
                      "std 1%% of aI, 2nd harmonic 5%%"
                      % (r["K_r"], err, r["a_I"], eI))
    # gauges given in the reverse order (dl < 0) give the same answer
    dl = 0.25 * L
    t, e1, e2 = two_gauge_record(0.05, x1, dl, 8)
    r1 = wa.goda_suzuki(t, e1, e2, dl, OMEGA, K, 10 * T, 38 * T)
    r2 = wa.goda_suzuki(t, e2, e1, -dl, OMEGA, K, 10 * T, 38 * T)
    check("goda_suzuki_reversed_gauges",
          abs(r1["K_r"] - r2["K_r"]) < 1e-12,
          "Kr %.5f vs %.5f" % (r1["K_r"], r2["K_r"]))
    # gauge spacing outside the usable range warns
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        wa.goda_suzuki(t, e1, e2, 0.5 * L, OMEGA, K, 10 * T, 38 * T)
    check("goda_suzuki_range_warning",
          any("outside (0.05, 0.45)" in str(x.message) for x in w),
          "dl/L = 0.5 warns")


def test_incident_reflected():
    # an incident and a reflected wave of harmonics 1 and 2 (each free, at
    # its own wave number) on 12 irregular gauges over 1.3 L, 1% noise
    rng = np.random.default_rng(11)
    x = 20.0 + np.sort(rng.uniform(0, 1.3 * L, 12))
    t = nonuniform_times(40 * T, 0.01 * T, 0.03 * T, 12)
    k2 = wa.wavenumber(2 * OMEGA, DEPTH)
    a1, r1, a2, r2 = H / 2, 0.08, 0.2 * H / 2, 0.3
    eta = np.empty((len(t), len(x)))
    for j, xj in enumerate(x):
        eta[:, j] = (a1 * np.cos(OMEGA * t - K * xj)
                     + r1 * a1 * np.cos(OMEGA * t + K * xj + 0.7)
                     + a2 * np.cos(2 * OMEGA * t - k2 * xj + 0.4)
                     + r2 * a2 * np.cos(2 * OMEGA * t + k2 * xj - 1.1)
                     + 0.01 * a1 * rng.standard_normal(len(t)))
    for n, aI, Kr, k in ((1, a1, r1, K), (2, a2, r2, k2)):
        r = wa.incident_reflected(t, eta, x, OMEGA, k, 5 * T, 38 * T, n=n,
                                  nharm=2)
        check("incident_reflected harmonic %d" % n,
              abs(r["K_r"] - Kr) < 0.002 and abs(r["a_I"] - aI) < 0.002 * aI
              and r["misfit"] < 0.01,
              "Kr %.4f (exact %g) aI/exact %.5f misfit %.1e, noise 1%% of a1"
              % (r["K_r"], Kr, r["a_I"] / aI, r["misfit"]))
    # on two gauges it is Goda & Suzuki's
    dl = 0.3 * L
    tg, e1, e2 = two_gauge_record(0.05, 20.0, dl, 9)
    g = wa.goda_suzuki(tg, e1, e2, dl, OMEGA, K, 10 * T, 38 * T)
    r = wa.incident_reflected(tg, np.column_stack([e1, e2]), [20.0, 20.0 + dl],
                              OMEGA, K, 10 * T, 38 * T)
    check("incident_reflected_two_gauges_is_goda_suzuki",
          abs(r["K_r"] - g["K_r"]) < 1e-9 and abs(r["a_I"] - g["a_I"]) < 1e-12,
          "Kr %.6f vs %.6f" % (r["K_r"], g["K_r"]))


def test_drift():
    t = nonuniform_times(40 * T, 0.004, 0.016, 11)
    n = 30
    t0 = 5 * T
    drift_true = 0.005 * H            # between first and last period centres
    beta = drift_true / ((n - 1) * T)
    e = wa.linear_eta(7.5, t, H, OMEGA, K) + 1e-3 + beta * t
    d = wa.mean_level_drift(t, e, T, n, t0, H)
    err = abs(d["drift_rel_H"] - 0.005)
    check("mean_level_drift_linear", err < 1e-5 and
          abs(d["trend_rel_H"] - 0.005) < 1e-5,
          "drift %.5f%% of H (true 0.5%%), trend %.5f%%, over %d periods"
          % (100 * d["drift_rel_H"], 100 * d["trend_rel_H"], d["n_periods"]))
    e0 = wa.linear_eta(7.5, t, H, OMEGA, K) + 1e-3
    d0 = wa.mean_level_drift(t, e0, T, n, t0, H)
    check("mean_level_drift_none", abs(d0["drift_rel_H"]) < 1e-5,
          "drift %.2e of H (true 0); period means %.6f"
          % (d0["drift_rel_H"], d0["period_mean"][0]))
    # a step in the mean (water lost through the absorber, say)
    e1 = e0 - 0.002 * H * (t > 20 * T)
    d1 = wa.mean_level_drift(t, e1, T, n, t0, H)
    check("mean_level_drift_step", abs(d1["drift_rel_H"] + 0.002) < 1e-5,
          "drift %.5f%% of H (true -0.2%%)" % (100 * d1["drift_rel_H"]))
    tc, rm = wa.running_mean(t, e0, T)
    check("running_mean", np.max(np.abs(rm - 1e-3)) < 1e-5 * H,
          "max |running mean - 1e-3| %.1e" % np.max(np.abs(rm - 1e-3)))


def run_cli(args):
    p = subprocess.run([sys.executable, os.path.join(HERE, "waveAnalysis.py")]
                       + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    kv = {}
    for line in p.stdout.splitlines():
        s = line.split()
        if len(s) == 2:
            try:
                kv[s[0]] = float(s[1])
            except ValueError:
                kv[s[0]] = s[1]
    return p.returncode, kv, p.stderr


def test_cli(tmp):
    # ramped linear wave at x = 3h and two gauges for reflection
    t = nonuniform_times(40 * T, 0.004, 0.016, 21)
    xs = [3 * DEPTH, 20.0, 20.0 + 0.25 * L]
    cols = []
    for x in xs:
        e = wa.linear_eta_ramped(x, t, H, OMEGA, K, DEPTH, 0.0,
                                 math.radians(10.0))
        if x > 10:
            tau = t - (x - 0.0) / wa.group_velocity(OMEGA, K, DEPTH)
            e = e + 0.03 * wa.ramp(tau - 2 * T, T) * 0.5 * H * np.cos(
                K * x + OMEGA * t + 0.5)
        cols.append(e)
    p = os.path.join(tmp, "tank.dat")
    wa.write_gauges(p, t, np.column_stack(cols),
                    [[x, 0.0125, 1.25] for x in xs], 2.5)
    rc, kv, err = run_cli(["stats", p, "--gauge", "0", "--H", str(H), "--T",
                           repr(T), "--h", str(DEPTH)])
    ok = (rc == 0 and abs(kv.get("Hrel_error_pct", 99)) < 0.1
          and abs(kv.get("Trel_error_pct", 99)) < 0.1
          and abs(kv.get("phase_deg_vs_linear", 99) - 10.0) < 0.36)
    check("cli_stats", ok, "rc %d Hrel_error_pct %s Trel_error_pct %s "
          "phase_deg_vs_linear %s (true 10) t0 %s %s"
          % (rc, kv.get("Hrel_error_pct"), kv.get("Trel_error_pct"),
             kv.get("phase_deg_vs_linear"), kv.get("t0"), err.strip()))
    # the same record against a theory lagging by the same 10 degrees
    # (--phase-deg is linear_eta's phase): no phase difference left
    rc, kv, err = run_cli(["stats", p, "--gauge", "0", "--H", str(H), "--T",
                           repr(T), "--h", str(DEPTH), "--phase-deg", "10"])
    check("cli_stats_phase", rc == 0 and abs(kv.get("phase_deg_vs_linear", 99)) < 0.36,
          "rc %d phase_deg_vs_linear %s (true 0) %s"
          % (rc, kv.get("phase_deg_vs_linear"), err.strip()))
    rc, kv, err = run_cli(["reflection", p, "--gauges", "1", "2", "--T",
                           repr(T), "--h", str(DEPTH), "--t0", str(25 * T),
                           "--t1", str(39 * T)])
    ok = rc == 0 and abs(kv.get("Kr", 99) - 0.03) < 0.002
    check("cli_reflection", ok, "rc %d aI %s aR %s Kr %s (true 0.03) %s"
          % (rc, kv.get("aI"), kv.get("aR"), kv.get("Kr"), err.strip()))
    rc, kv, err = run_cli(["drift", p, "--gauge", "0", "--T", repr(T),
                           "--H", str(H), "--nperiods", "30", "--t0",
                           str(5 * T)])
    check("cli_drift", rc == 0 and abs(kv.get("drift_pct_H", 99)) < 1e-3,
          "rc %d drift_pct_H %s %s" % (rc, kv.get("drift_pct_H"),
                                       err.strip()))
    png = os.path.join(tmp, "a13.png")
    rc, kv, err = run_cli(["plot-appendixA", "--series", p, "--gauge", "0",
                           "--H", str(H), "--T", repr(T), "--h", str(DEPTH),
                           "--phase-deg", "10", "--out", png])
    check("cli_plot_appendixA", rc == 0 and os.path.getsize(png) > 1000
          if os.path.exists(png) else False, "rc %d %s" % (rc, err.strip()))
    rfile = os.path.join(tmp, "refl.txt")
    with open(rfile, "w") as f:
        f.write("aI 0.05\naR 0.0005\nKr 0.01\n")
    png = os.path.join(tmp, "kr.png")
    rc, kv, err = run_cli(["plot-kr", "--cases", "1:" + p, "2:" + rfile,
                           "--gauges", "1", "2", "--T", repr(T), "--h",
                           str(DEPTH), "--t0", str(25 * T), "--t1",
                           str(39 * T), "--out", png])
    check("cli_plot_kr", rc == 0 and os.path.exists(png)
          and os.path.getsize(png) > 1000, "rc %d %s" % (rc, err.strip()))


def test_converter(tmp):
    # interfaceHeight output (OpenFOAM.com v2006+/.org format), restarted
    case = os.path.join(tmp, "ifcase")
    locs = [(7.5, 0.0, 2.0), (9.0, 0.0, 1.0)]
    swl = 2.5
    segs = {"0": np.linspace(0, 2, 41), "1.5": np.linspace(1.5, 3, 31)}
    for d, ts in segs.items():
        dd = os.path.join(case, "postProcessing", "interfaceHeight1", d)
        os.makedirs(dd)
        with open(os.path.join(dd, "height.dat"), "w") as f:
            for i, l in enumerate(locs):
                f.write("# Location %d    : (%g %g %g)\n" % ((i,) + l))
            f.write("# hB            : Interface height above the boundary\n"
                    "# hL            : Interface height above the location\n"
                    "# Location      \t0\t \t1\t \n"
                    "# Time          \thB\thL\thB\thL\n")
            for t in ts:
                eta = [0.05 * math.sin(t + i) for i in range(2)]
                f.write("%g" % t)
                for i, l in enumerate(locs):
                    zi = swl + eta[i]
                    f.write("\t%.10g\t%.10g" % (zi - 0.0, zi - l[2]))
                f.write("\n")
    out = os.path.join(tmp, "if.dat")
    p = subprocess.run([sys.executable,
                        os.path.join(HERE, "waveInterFoamGauges.py"),
                        "interfaceHeight", case, "--swl", str(swl), "-o", out],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    ok = p.returncode == 0
    if ok:
        t, eta, pos = wa.read_gauges(out)
        ref = np.column_stack([0.05 * np.sin(t + i) for i in range(2)])
        ok = (np.max(np.abs(eta - ref)) < 1e-9 and np.allclose(pos, locs)
              and len(t) == 30 + 31 and abs(t[-1] - 3) < 1e-12)
    check("converter_interfaceHeight", ok,
          "eta = z_loc + hL - swl, restart joined %s" % p.stderr.strip())
    # alpha integral of a sharp step sampled off the grid
    z = np.linspace(0.3, 1.0, 57)
    zi = wig.integrate_alpha(z, (z < 0.61).astype(float))
    dz = z[1] - z[0]
    check("integrate_alpha_step", abs(zi - 0.61) <= 0.5 * dz,
          "interface %.4f (true 0.61, sample spacing %.4f)" % (zi, dz))
    # sets output (v1912): vertical lines, axis z / xyz / distance
    case = os.path.join(tmp, "setcase")
    os.makedirs(os.path.join(case, "system"))
    with open(os.path.join(case, "system", "controlDict"), "w") as f:
        f.write("""functions { gauges { type sets; libs (sampling);
  setFormat raw; fields (alpha.water U);
  sets (
    a { type uniform; axis z; start (4 0.02 0); end (4 0.02 3); nPoints 121; }
    b { type uniform; axis xyz; start (5 0.02 1); end (5 0.02 3); nPoints 81; }
    // c is sampled by distance from its start
    c { type uniform; axis distance; start (6 0.02 1.5); end (6 0.02 3.5);
        nPoints 161; }
  ); } }
""")
    cells = 0.025

    zc = (np.arange(int(4.0 / cells)) + 0.5) * cells

    def alpha_col(z, zs):
        # cell-averaged volume fraction on a 0.025 m grid, interpolated
        # linearly between cell centres (like cellPoint on a uniform grid)
        a_c = np.clip((zs - (zc - 0.5 * cells)) / cells, 0, 1)
        return np.interp(z, zc, a_c)
    times = np.linspace(0.1, 2.0, 20)
    zsurf = {"a": lambda t: swl + 0.04 * math.cos(3 * t),
             "b": lambda t: swl - 0.03 * math.sin(2 * t),
             "c": lambda t: swl + 0.01}
    for t in times:
        dd = os.path.join(case, "postProcessing", "gauges", "%g" % t)
        os.makedirs(dd)
        z = np.linspace(0, 3, 121)
        np.savetxt(os.path.join(dd, "a_alpha.water_p_rgh.xy"), np.column_stack(
            [z, 1.0001 * np.minimum(1, alpha_col(z, zsurf["a"](t)) * 1.0001),
             np.zeros_like(z)]), delimiter=" \t")
        np.savetxt(os.path.join(dd, "a_U.xy"), np.zeros((121, 4)))
        z = np.linspace(1, 3, 81)
        np.savetxt(os.path.join(dd, "b_alpha.water.xy"), np.column_stack(
            [5 + 0 * z, 0.02 + 0 * z, z, alpha_col(z, zsurf["b"](t))]))
        d = np.linspace(0, 2, 161)
        np.savetxt(os.path.join(dd, "c_alpha.water.xy"), np.column_stack(
            [d, alpha_col(1.5 + d, zsurf["c"](t))]))
    out = os.path.join(tmp, "sets.dat")
    p = subprocess.run([sys.executable,
                        os.path.join(HERE, "waveInterFoamGauges.py"), "sets",
                        case, "--name", "gauges", "--swl", str(swl), "-o",
                        out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    ok = p.returncode == 0
    err = float("nan")
    if ok:
        t, eta, pos = wa.read_gauges(out)
        ref = np.column_stack([[zsurf[s](tt) - swl for tt in t]
                               for s in "abc"])
        err = np.max(np.abs(eta - ref))
        ok = (err < 0.05 * cells and np.allclose(pos, [[4, 0.02, 0],
                                                      [5, 0.02, 1],
                                                      [6, 0.02, 1.5]]))
    check("converter_sets", ok, "axis z/xyz/distance, alpha integral: max "
          "|eta err| %.2e m (cell %g m) %s" % (err, cells, p.stderr.strip()))


def test_near_field():
    """Piston near field: the evanescent roots satisfy their dispersion
    relation; the modes' horizontal velocities at the paddle add up to the
    piston's uniform velocity (the same orthogonality gives the C_m of
    piston_near_field); far away only the progressive wave is left."""
    km = wa.evanescent_wavenumbers(OMEGA, DEPTH, 200)
    res = np.max(np.abs(OMEGA ** 2 + wa.G * km * np.tan(km * DEPTH))) / OMEGA ** 2
    check("nearfield_roots", res < 1e-9 and np.all(np.diff(km) > 0),
          "200 roots of w^2 = -g k tan kh, largest relative residual %.1e" % res)
    # u(0, z)/U = 4 sinh kh cosh k(h+z)/(sinh 2kh + 2kh)
    #           + sum_m 4 sin k_m h cos k_m(h+z)/(sin 2k_m h + 2 k_m h)
    z = np.linspace(-0.8 * DEPTH, -0.2 * DEPTH, 7)
    u = (4 * math.sinh(K * DEPTH) * np.cosh(K * (DEPTH + z))
         / (math.sinh(2 * K * DEPTH) + 2 * K * DEPTH))
    u = u + (4 * np.sin(km * DEPTH)[None, :] * np.cos(np.outer(DEPTH + z, km))
             / (np.sin(2 * km * DEPTH) + 2 * km * DEPTH)[None, :]).sum(axis=1)
    err = np.max(np.abs(u - 1))
    check("nearfield_pistonVelocity", err < 0.01,
          "sum of 1 + 200 modes at the paddle, mid-depth: max |u/U - 1| = %.4f" % err)
    B = wa.piston_near_field([0.5, 3.0, 20.0], OMEGA, DEPTH)
    check("nearfield_amplitude", abs(B[2] - 1) < 1e-6 and abs(B[0]) > 1.2
          and abs(B[1]) < 1,
          "|B| = %.4f, %.4f, %.6f at 0.5, 3, 20 m from the paddle"
          % tuple(abs(B)))


def test_amplitude_decay():
    """A cosine losing 2% per period, sampled at random steps, with a
    second harmonic and an offset: the fitted rate is 2% per period."""
    t = nonuniform_times(10.3 * T, 0.005, 0.03, 7)
    e = (0.05 * 0.98 ** (t / T) * np.cos(OMEGA * t + 0.3)
         + 0.004 * np.cos(2 * OMEGA * t) + 0.001)
    amps, rate = wa.amplitude_decay(t, e, OMEGA)
    check("amplitude_decay", len(amps) == 10 and abs(rate - 0.0202) < 0.001,
          "%d periods, %.3f%% per period (exact -ln 0.98 = 2.020%%)"
          % (len(amps), 100 * rate))


def test_stokes_phase():
    """The third-order Stokes wave of a given frequency against its
    deep-water limits: k = k_lin (1 - (ka)^2) with no mean current, and a
    mean current U shifting k by -k U / c_g (Doppler at fixed omega). The
    neglected terms are of relative order (ka)^2 = 0.0025 for ka = 0.05
    (with a coefficient of about 3 in the first: 0.7% measured), so 1% is
    strict; a vanishing wave has no shift."""
    h, omega = 50.0, 2 * math.pi / 1.6392          # kh = 75: deep water
    k = wa.wavenumber(omega, h)
    a, x = 0.05 / k, 10.0                           # ka = 0.05
    shift, U = wa.stokes_phase_shift(omega, h, a, x)
    want = -(k * a) ** 2 * k * x
    check("stokes_phase deep water", abs(shift / want - 1) < 1e-2 and U == 0.0,
          "%.6g rad against -(ka)^2 k x = %.6g" % (shift, want))
    # the Stokes drift's flux carried (mean_flux = g a^2 k / 2 omega): no current
    drift = wa.G * a ** 2 * k / (2 * omega)   # g a^2/(2c), written out
    same, U0 = wa.stokes_phase_shift(omega, h, a, x, mean_flux=drift)
    check("stokes_phase drift carried = no current", abs(same - shift) < 1e-12 and
          abs(U0) < 1e-15, "%.3g rad apart" % abs(same - shift))
    closed, Uc = wa.stokes_phase_shift(omega, h, a, x, mean_flux=0.0)
    cg = wa.group_velocity(omega, k, h)
    doppler = -k * Uc / cg * x
    check("stokes_phase return current", Uc < 0 and
          abs((closed - shift) / doppler - 1) < 1e-2,
          "U %.4g m/s, shift %.6g rad against Doppler %.6g" % (Uc, closed - shift, doppler))
    tiny, _ = wa.stokes_phase_shift(omega, h, 1e-6, x)
    check("stokes_phase vanishing wave", abs(tiny) < 1e-9, "%.3g rad" % tiny)
    # the flume's error against the Stokes wave (flumeStokes.py): none for
    # the Stokes wave itself, and for the linear wave exactly the error the
    # Stokes wave has against it, |exp(i phase_S) - 1|
    import flumeStokes
    ps = flumeStokes.stokes_phase_deg(0.0)
    own = flumeStokes.stokes_error(0.0, ps, 0.0)
    lin = flumeStokes.stokes_error(0.0, 0.0, 0.0)
    check("flumeStokes error", own < 1e-12 and
          abs(lin - 200 * abs(math.sin(math.radians(ps) / 2))) < 1e-12 and -3 < ps < -2,
          "phase %.3f deg (closed flume), Stokes wave %.2g%%, linear wave %.3f%%"
          % (ps, own, lin))


def test_solitary():
    """Goring's paddle sweeps the solitary wave's volume, 2 A/kappa per unit
    width over h: its stroke is 2 A/(kappa h) (RK4 on a 0.5 ms step, 1e-4
    of it in the tail left at t = 12 s); crests() recovers a sech^2 crest's
    arrival and height from random steps; Fenton's speed tends to
    sqrt(g h)(1 + e/2) for a small e."""
    import solitaryWave as sw
    a, h = 0.02, 0.1
    kappa = math.sqrt(3 * a / (4 * h ** 3))
    t, x = sw.goring_trajectory(a, h)
    stroke = 2 * a / (kappa * h)
    check("solitary paddle stroke", abs(x[-1] / stroke - 1) < 1e-3,
          "%.5f m against 2 A/(kappa h) = %.5f m" % (x[-1], stroke))
    c = 1.08
    ts = nonuniform_times(12, 0.004, 0.012, 11)
    xs = np.array([3.0, 6.0, 9.0])
    eta = np.array([a / np.cosh(kappa * (xg - c * (ts - 1.5))) ** 2 for xg in xs]).T
    times, heights = sw.crests(ts, eta)
    want = 1.5 + xs / c
    check("solitary crests", np.abs(times - want).max() < 1e-3
          and np.abs(heights / a - 1).max() < 2e-3,
          "arrivals off by %.2g s, heights by %.2g of A at 4-12 ms steps"
          % (np.abs(times - want).max(), np.abs(heights / a - 1).max()))
    e = 1e-3
    small = sw.fenton_speed(e * h, h) / math.sqrt(sw.G * h)
    check("solitary Fenton small e", abs(small - (1 + e / 2)) < 2 * e ** 2,
          "c/sqrt(g h) = %.7f at e = %g" % (small, e))


def test_bar_lags():
    """submergedBar.py's two alignments on synthetic gauges: a model whose
    every gauge is the data delayed by 0.2 s gives that lag both ways and
    no RMSE; with gauges 5-11 a further 0.08 s late, gauge 4's lag stays
    0.2 s, the one shift fitted to all gauges is the seven late ones', and
    their RMSE vanishes there."""
    import submergedBar as sb
    td = np.arange(33.0, 39.0, 0.085)
    tm = nonuniform_times(40, 0.005, 0.02, 5)

    def wave(t, n):
        p = sb.OMEGA * t - 0.7 * n
        return 0.01 * np.cos(p) + 0.004 * np.cos(2 * p + 0.3 * n) + 0.002 * np.cos(3 * p)

    data = {n: (td, wave(td, n)) for n in sb.MEASURED}
    for late, name in ((0.0, "uniform"), (0.08, "gauges 5-11 late")):
        model = {n: wave(tm - 0.2 - (late if n > 4 else 0.0), n) for n in sb.MEASURED}
        lag4, rows = sb.compare("synthetic", tm, model, data)
        common, rmse = sb.common_lag(tm, model, data, lag4)
        r4 = np.array([r[1] for r in rows])
        if late == 0:
            ok = abs(lag4 - 0.2) < 2e-3 and abs(common - 0.2) < 2e-3 and r4.max() < 0.01
        else:
            # seven of the eight gauges agree at 0.28 s: the mean RMSE,
            # a sum of distances, is least there
            ok = (abs(lag4 - 0.2) < 2e-3 and abs(common - lag4 - late) < 2e-3
                  and rmse[1:].max() < 0.01 < r4[1:].min())
        check("submergedBar lags, %s" % name, ok,
              "gauge-4 lag %.3f s, common %.3f s; RMSE/H at gauges 5-11 max %.3f, "
              "with the common shift %.3f" % (lag4, common, r4[1:].max(), rmse[1:].max()))


def main():
    with tempfile.TemporaryDirectory(prefix="waveAnalysis_test_") as tmp:
        test_solitary()
        test_bar_lags()
        test_theory()
        test_stokes_phase()
        test_near_field()
        test_amplitude_decay()
        test_gauge_file(tmp)
        test_linear_wave()
        test_goda_suzuki()
        test_incident_reflected()
        test_drift()
        test_cli(tmp)
        test_converter(tmp)
    print("%s: test_waveAnalysis %d failed" % ("FAIL" if nfail else "PASS",
                                               nfail))
    return 1 if nfail else 0


if __name__ == "__main__":
    sys.exit(main())
