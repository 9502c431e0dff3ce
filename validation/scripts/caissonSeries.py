#!/usr/bin/python3
"""Wave force, friction and displacement of the caisson breakwater.

    caissonSeries.py CASE [CASE ...] [--thickness DX] [--plot caisson.png]
                     [--compare] [--from T0] [--to T1] [--smooth W]
                     [--labels A,B,...]

picinFoam: postProcessing/caisson/0/body.dat (the body's centre, velocity
and fluid force) and postProcessing/friction/0/friction.dat (the
caissonFriction function object); interFoam: postProcessing/forces/0/
force.dat (OpenFOAM's forces function object on the caisson's patches).
Forces are divided by the mesh's thickness (--thickness, m; default 1) and
given per metre of breakwater. Prints per case the final displacement and
the largest landward and seaward forces; --plot draws the wave force, the
friction and the displacement against time; --compare takes the first
case as the reference (interFoam) and prints the root-mean-square
difference of every other case's horizontal force from it, over the
reference's times from --from to --to (linear interpolation), as a fraction of
the reference's peak force over the same window (and a line rmseRel X
with that fraction); --smooth W also after a running mean over W seconds
of both series (rmseRelSmooth X), which leaves the quasi-static force and
takes out the one-step impact spikes of picinFoam's pressure.
"""
import argparse
import os

import numpy as np


def rows(path):
    """The numbers of an OpenFOAM writeFile table (brackets dropped)"""
    out = []
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        out.append([float(w) for w in
                    line.replace('(', ' ').replace(')', ' ').split()])
    return np.array(out)


def name(case):
    """The case's directory name and its parent's (caissonBreakwater/picinFoam)"""
    p = os.path.abspath(case).rstrip('/').split('/')
    return '/'.join(p[-2:])


def series(case, thickness):
    """dict: label, t, wave force Fx (N/m); for picinFoam also x - x0 (m),
    friction (N/m) and its time"""
    body = os.path.join(case, 'postProcessing/caisson/0/body.dat')
    if os.path.isfile(body):
        d = rows(body)
        s = {'label': name(case), 't': d[:, 0],
             'F': d[:, 8]/thickness, 'X': d[:, 1] - d[0, 1]}
        fric = os.path.join(case, 'postProcessing/friction/0/friction.dat')
        if os.path.isfile(fric):
            f = rows(fric)
            s['tf'], s['friction'] = f[:, 0], f[:, 3]/thickness
        return s
    force = os.path.join(case, 'postProcessing/forces/0/force.dat')
    d = rows(force)
    # v1912 force.dat: Time, total (x y z), pressure (x y z), viscous (x y z)
    return {'label': name(case), 't': d[:, 0],
            'F': d[:, 1]/thickness}


def runningMean(t, F, tg, width):
    """F(t) averaged over [tg - width/2, tg + width/2] at the times tg, as
    the integral of the piecewise-linear series over the window"""
    I = np.concatenate([[0.0], np.cumsum(0.5*(F[1:] + F[:-1])*np.diff(t))])
    lo = np.clip(tg - width/2, t[0], t[-1])
    hi = np.clip(tg + width/2, t[0], t[-1])
    return (np.interp(hi, t, I) - np.interp(lo, t, I))/np.maximum(hi - lo, 1e-12)


def compare(all_, t0, t1, smooth):
    """RMSE of each series' force against the first's, on the first's times
    from t0 to t1, raw and (smooth > 0) both averaged over smooth seconds"""
    ref = all_[0]
    w = (ref['t'] >= t0) & (ref['t'] <= t1)
    peak = np.abs(ref['F'][w]).max()
    for s in all_[1:]:
        tw = ref['t'][w]
        keep = tw <= s['t'][-1]
        tw = tw[keep]
        Fr = ref['F'][w][keep]
        F = np.interp(tw, s['t'], s['F'])
        rmse = np.sqrt(np.mean((F - Fr)**2))
        print('%s against %s over t = %.2f-%.2f s: RMSE %.1f N/m = %.3f of'
              ' the peak %.1f N/m; peaks %.1f and %.1f N/m'
              % (s['label'], ref['label'], tw[0], tw[-1], rmse,
                 rmse/peak, peak, np.abs(F).max(), peak))
        print('rmseRel %.4f' % (rmse/peak))
        if smooth > 0:
            Fs = runningMean(s['t'], s['F'], tw, smooth)
            Frs = runningMean(ref['t'], ref['F'], tw, smooth)
            rs = np.sqrt(np.mean((Fs - Frs)**2))
            print('  both averaged over %g s: RMSE %.1f N/m = %.3f of the peak'
                  % (smooth, rs, rs/peak))
            print('rmseRelSmooth %.4f' % (rs/peak))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('cases', nargs='+')
    ap.add_argument('--thickness', type=float, default=1.0)
    ap.add_argument('--plot')
    ap.add_argument('--compare', action='store_true')
    ap.add_argument('--from', dest='t0', type=float, default=0.0)
    ap.add_argument('--to', dest='t1', type=float, default=float('inf'))
    ap.add_argument('--smooth', type=float, default=0.0)
    ap.add_argument('--labels', help='comma-separated names of the cases')
    a = ap.parse_args()

    all_ = [series(c, a.thickness) for c in a.cases]
    if a.labels:
        for s, l in zip(all_, a.labels.split(',')):
            s['label'] = l
    for s in all_:
        line = '%s: wave force from %.1f to %.1f N/m' \
            % (s['label'], s['F'].min(), s['F'].max())
        if 'X' in s:
            line += ', displacement at t = %.3f s: %.5f m (from %.5f to %.5f m)' \
                % (s['t'][-1], s['X'][-1], s['X'].min(), s['X'].max())
        print(line)

    if a.compare and len(all_) > 1:
        compare(all_, a.t0, a.t1, a.smooth)

    if a.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        moving = [s for s in all_ if 'X' in s and np.ptp(s['X']) > 0]
        n = 2 if moving else 1
        fig, ax = plt.subplots(n, 1, figsize=(9, 3.2*n), sharex=True,
                               squeeze=False)
        for s in all_:
            ax[0, 0].plot(s['t'], s['F'], lw=0.8,
                          label='wave force, ' + s['label'])
            if 'friction' in s and moving:
                ax[0, 0].plot(s['tf'], s['friction'], lw=0.8,
                              label='friction, ' + s['label'])
        ax[0, 0].set_ylabel('horizontal force (N/m)')
        ax[0, 0].legend(fontsize=7)
        ax[0, 0].grid(alpha=0.3)
        if moving:
            for s in moving:
                ax[1, 0].plot(s['t'], 1000*s['X'], lw=0.8, label=s['label'])
            ax[1, 0].set_ylabel('displacement (mm)')
            ax[1, 0].legend(fontsize=7)
            ax[1, 0].grid(alpha=0.3)
        ax[-1, 0].set_xlabel('t (s)')
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)
        print('Plot: %s' % a.plot)


if __name__ == '__main__':
    main()
