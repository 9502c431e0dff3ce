"""Checks of the rigid-body tests (applications/test/bodies/Alltest).

Each check prints PASS:/FAIL: <name> <details>; the exit code is non-zero
when any failed. Reads postProcessing/<body>/0/body.dat: time (column 0), centre of
mass x y z (1-3), angle (4, degrees), velocity x y z (5-7), fluid force x y z (8-10),
external force x y z (11-13), angular velocity (14), fluid moment (15),
external moment (16), viscous force x y z (17-19), viscous moment (20).
"""
import argparse, math, os, re, sys
import numpy as np

nFail = 0


def check(name, ok, details):
    global nFail
    print("%s: %s %s" % ("PASS" if ok else "FAIL", name, details))
    if not ok:
        nFail += 1


def body(case, name):
    p = os.path.join(case, "postProcessing", name, "0", "body.dat")
    rows = [list(map(float, l.split())) for l in open(p) if l.strip() and not l.startswith("#")]
    return np.array(rows)


def floating(a):
    d = body(a.case, a.body)
    y = d[:, 2]
    dev = np.max(abs(y - a.centre))
    vmax = np.max(abs(d[:, 5:8]))
    vLimit = 1e-3*math.sqrt(9.81*a.draft)
    check(a.name + ".steps", len(d) >= a.steps, "%d steps (at least %d)" % (len(d), a.steps))
    check(a.name + ".draft", dev < 0.01*a.draft,
          "largest departure from the Archimedes position %.3g m = %.3g%% of the draft %g m (limit 1%%)"
          % (dev, 100*dev/a.draft, a.draft))
    check(a.name + ".velocity", vmax < vLimit,
          "largest body velocity %.3g m/s (limit 1e-3 sqrt(g D) = %.3g m/s)" % (vmax, vLimit))


def heave(a):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import heaveModes as hm
    d = body(a.case, a.body)
    t, z = d[:, 0], d[:, 2] - a.centre
    Tsim, nSim = hm.upCrossingPeriod(t, z)
    tl = np.linspace(0, t[-1], 8001)
    M = a.rho*(a.x2 - a.x1)*a.draft
    zl, w, part, k = hm.release(a.width, a.depth, a.x1, a.x2, a.draft, a.rho, M,
                                z[0], a.nx, a.ny, tl)
    Tlin, nLin = hm.upCrossingPeriod(tl, zl)
    Tmode = 2*math.pi/w[k]
    C33 = a.rho*9.81*(a.x2 - a.x1)
    A33 = C33*(Tmode/(2*math.pi))**2 - M
    print("INFO: %s linear potential flow in the tank: heave mode T = %.4f s, added mass A33 = %.3g kg/m = %.2f M"
          " (T = 2 pi sqrt((M + A33)/(rho g B))), next mode %.4f s carrying %.0f%% of the release"
          % (a.name, Tmode, A33, A33/M, 2*math.pi/w[np.argsort(-abs(part))[1]],
             100*abs(part[np.argsort(-abs(part))[1]])/abs(part[k])))
    err = abs(Tsim/Tlin - 1)
    check(a.name + ".period", err < 0.05 and nSim >= 3,
          "mean up-crossing period %.4f s over %d crossings, linear theory %.4f s (%.2f%%, limit 5%%)"
          % (Tsim, nSim, Tlin, 100*err))
    last = abs(z[t > t[-1] - Tlin]).max()
    check(a.name + ".bounded", last < abs(z[0]),
          "amplitude over the last period %.3g m below the release offset %.3g m" % (last, abs(z[0])))


def pitch(a):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import heaveModes as hm
    d = body(a.case, a.body)
    t, th = d[:, 0], np.radians(d[:, 4])
    Tsim, nSim = hm.upCrossingPeriod(t, th)
    B, H, dr = a.x2 - a.x1, a.height, a.draft
    M = a.rho*B*dr
    I = M*(B**2 + H**2)/12
    GM = dr/2 + B**2/(12*dr) - H/2
    C55 = a.rho*9.81*B*dr*GM
    tl = np.linspace(0, t[-1], 8001)
    thl, w, part, k = hm.release(a.width, a.depth, a.x1, a.x2, dr, a.rho, I, th[0],
                                 a.nx, a.ny, tl, dof="pitch", H=H, C=C55)
    Tlin, nLin = hm.upCrossingPeriod(tl, thl)
    Tmode = 2*math.pi/w[k]
    A55 = C55*(Tmode/(2*math.pi))**2 - I
    print("INFO: %s linear potential flow in the tank: GM %.4f m, pitch mode T = %.4f s, added inertia A55 = %.3g kg m = %.2f I"
          " (T = 2 pi sqrt((I + A55)/(rho g V GM)); %.4f s without it)"
          % (a.name, GM, Tmode, A55, A55/I, 2*math.pi*math.sqrt(I/C55)))
    err = abs(Tsim/Tlin - 1)
    check(a.name + ".period", err < 0.05 and nSim >= 3,
          "mean up-crossing period of the angle %.4f s over %d crossings, linear theory %.4f s (%.2f%%, limit 5%%)"
          % (Tsim, nSim, Tlin, 100*err))
    last = abs(th[t > t[-1] - Tlin]).max()
    check(a.name + ".bounded", last < abs(th[0]),
          "amplitude over the last period %.3g deg below the release angle %.3g deg"
          % (math.degrees(last), math.degrees(abs(th[0]))))


def massVolume(case, name):
    """The body's mass (kg) and volume (m^3) from the header of its body.dat"""
    head = open(os.path.join(case, "postProcessing", name, "0", "body.dat")).read()
    m = re.search(r"mass ([0-9.eE+-]+) kg, volume ([0-9.eE+-]+) m", head)
    return float(m.group(1)), float(m.group(2))


def sinking(a):
    d = body(a.case, a.body)
    t, y, v = d[:, 0], d[:, 2], d[:, 6]
    bottom = y - a.half - a.bed
    w = (y < a.upper) & (y > a.lower)
    tw, vw = t[w], v[w]
    n = len(vw)//2
    v1, v2 = vw[:n].mean(), vw[n:].mean()
    # Steady: over the lower half of the descent the net force on the box
    # has fallen below 2% of its weight less buoyancy (released, it
    # accelerates at (rho_s - rho)/(rho_s + C_a rho) g, 0.55 of that for a
    # square's added mass C_a ~ 1.2): the mean acceleration there, a
    # straight line through v(t), against g (rho_s - rho)/rho_s
    accel = abs(np.polyfit(tw[n:], vw[n:], 1)[0]) if n > 10 else float("inf")
    M, Vb = massVolume(a.case, a.body)
    rhoS = M/Vb
    gNet = 9.81*(rhoS - a.rho)/rhoS
    check(a.name + ".steady", accel < 0.02*gNet,
          "mean velocity %.4f m/s and %.4f m/s over the two halves of the descent between y = %g and %g m;"
          " acceleration over the lower half %.3g m/s2 = %.2f%% of g (rho_s - rho)/rho_s = %.3g m/s2 (limit 2%%)"
          % (v1, v2, a.lower, a.upper, accel, 100*accel/gNet, gNet))
    check(a.name + ".bed", bottom.min() >= -1e-9 and abs(v[-1]) < 1e-12 and abs(bottom[-1]) < 1e-6,
          "lowest bottom %.3g m above the bed at %g m, at the end on the bed at %.3g m with velocity %.3g m/s"
          % (bottom.min(), a.bed, bottom[-1], v[-1]))


def stable(a):
    d = body(a.case, a.body)
    finite = np.isfinite(d).all()
    vmax = np.max(abs(d[:, 5:8])) if finite else float("nan")
    vLimit = math.sqrt(2*9.81*a.height)
    check(a.name, finite and vmax < vLimit and d[-1, 0] >= a.end - 1e-9,
          "ran to %g s, finite, largest body speed %.3g m/s (free fall over the tank %.3g m/s)"
          % (d[-1, 0], vmax, vLimit))


def friction(a):
    d = body(a.case, a.body)
    t, x, u = d[:, 0], d[:, 1], d[:, 5]
    if a.accel == 0:
        moved = max(abs(x - x[0]).max(), abs(u).max())
        check(a.name, moved == 0, "force %g N below mu W = %g N: largest displacement or velocity %.3g (at rest: 0)"
              % (a.force, a.muW, moved))
    else:
        h = len(t)//2
        slope = np.polyfit(t[h:], u[h:], 1)[0]
        err = abs(slope/a.accel - 1)
        check(a.name, err < 1e-6, "force %g N above mu W = %g N: acceleration %.8g m/s2, (F - mu W)/m = %.8g (limit 1e-6 relative)"
              % (a.force, a.muW, slope, a.accel))


def frictionTable(case, name):
    """postProcessing/<name>/0/friction.dat: time, velocity, applied, friction"""
    p = os.path.join(case, "postProcessing", name, "0", "friction.dat")
    return np.array([list(map(float, l.split())) for l in open(p) if l.strip() and not l.startswith("#")])


def held(a):
    """Static friction in a flow: while at rest the friction is minus the step's applied force up to
    mu W; the block does not move before the applied force first passes mu W"""
    d = body(a.case, a.body)
    f = frictionTable(a.case, "friction")
    n = min(len(d), len(f))
    d, f = d[:n], f[:n]
    x, u = d[:, 1] - d[0, 1], d[:, 5]
    v, Fa, Ff = f[:, 1], f[:, 2], f[:, 3]
    rest = abs(v) <= a.threshold
    # At rest the friction stops the body within the step: -(applied + M v/dt), up to mu W
    dt = np.diff(np.concatenate(([0.0], d[:, 0])))
    need = Fa + a.mass*v/dt
    over = np.nonzero(abs(Fa) > a.muW*(1 + 1e-9))[0]
    first = over[0] if len(over) else n
    # friction.dat has 8 digits (writePrecision 8) of forces up to about 2 mu W: 1e-7 of mu W
    within = rest & (abs(need) <= a.muW)
    err = abs(Ff[within] + need[within]).max()/a.muW if within.any() else 0.0
    check(a.name + ".static", within.any() and err < 1e-7,
          "at rest within mu W = %g N (%d steps): friction + applied force + M v/dt %.3g mu W (limit 1e-7)"
          % (a.muW, within.sum(), err))
    moved = max(abs(x[:first]).max(), abs(u[:first]).max()) if first > 0 else 0.0
    check(a.name + ".stays", moved < 1e-12,
          "before the applied force passes mu W (step %d of %d, largest |applied| %.4g N): displacement or"
          " velocity %.3g (limit 1e-12)" % (first, n, abs(Fa).max(), moved))
    if a.slides:
        check(a.name + ".slides", first < n and abs(x[-1]) > 1e-3,
              "the applied force passes mu W at t = %.4g s; final displacement %.4g m (moves: > 1 mm)"
              % (d[min(first, n - 1), 0], x[-1]))
    else:
        check(a.name + ".pushed", first == n and abs(Fa).max() > 0.3*a.muW,
              "the water's largest push %.4g N, between 0.3 mu W and mu W = %g N (it loads the hold)"
              % (abs(Fa).max(), a.muW))


def moment(a):
    d = body(a.case, a.body)
    t, omega, Mext = d[:, 0], d[:, 14], d[:, 16]
    h = len(t)//2
    slope = np.polyfit(t[h:], omega[h:], 1)[0]
    expect = a.moment/a.inertia
    err = abs(slope/expect - 1)
    check(a.name + ".accel", err < 1e-4,
          "angular acceleration %.8g rad/s2 under the moment %g N m, M/J = %.8g (%.2g relative, limit 1e-4)"
          % (slope, a.moment, expect, err))
    check(a.name + ".written", np.allclose(Mext, a.moment, rtol=1e-9),
          "Mext in body.dat from %g to %g N m (the moment given: %g)" % (Mext.min(), Mext.max(), a.moment))


# body.dat's world columns (3D): angular velocity, fluid and external moment,
# rotation vector (degrees)
W_COLS, MEXT_COLS, ROT_COLS = slice(21, 24), slice(27, 30), slice(33, 36)


def moment3D(a):
    """Constant moment about principal axis a.axis from rest: the angular
    acceleration M/I about that axis alone, the rotation vector M t^2/(2 I)"""
    d = body(a.case, a.body)
    t, w, rot = d[:, 0], d[:, W_COLS], np.radians(d[:, ROT_COLS])
    k = a.axis
    h = len(t)//2
    slope = np.polyfit(t[h:], w[h:, k], 1)[0]
    expect = a.moment/a.inertia
    err = abs(slope/expect - 1)
    check(a.name + ".accel", err < 1e-4,
          "angular acceleration about axis %d %.8g rad/s2 under the moment %g N m, M/I = %.8g (%.2g relative, limit 1e-4)"
          % (k, slope, a.moment, expect, err))
    others = np.delete(w, k, axis=1)
    off = abs(others).max()/abs(w[:, k]).max()
    check(a.name + ".principal", off < 1e-9,
          "angular velocity about the other axes %.2g of that about axis %d (limit 1e-9)" % (off, k))
    # the step's angular velocity summed over the steps: above M t^2/(2I) by dt/t
    dt = t[1] - t[0]
    T = t[-1]
    theta = 0.5*expect*T**2
    errT = abs(rot[-1, k]/theta - 1)
    check(a.name + ".angle", errT < 1.2*dt/T,
          "rotation at t = %g s %.6g rad, M t^2/(2 I) = %.6g rad (%.2g relative, limit 1.2 dt/t = %.2g)"
          % (T, rot[-1, k], theta, errT, 1.2*dt/T))


def rotationTensor(r):
    """Right-handed rotation of rotation vector r (radians)"""
    a = np.linalg.norm(r)
    if a == 0:
        return np.eye(3)
    n = r/a
    W = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.cos(a)*np.eye(3) + np.sin(a)*W + (1 - np.cos(a))*np.outer(n, n)


def spin3D(a):
    """Torque-free rotation: the angular momentum Q I0 Q^T omega (world) and the
    kinetic energy constant, as fractions of their start values"""
    d = body(a.case, a.body)
    t, w, rot = d[:, 0], d[:, W_COLS], np.radians(d[:, ROT_COLS])
    I0 = np.diag(a.inertia0)
    L, E = [], []
    for i in range(len(t)):
        Q = rotationTensor(rot[i])
        I = Q @ I0 @ Q.T
        L.append(I @ w[i])
        E.append(0.5*w[i] @ I @ w[i])
    L, E = np.array(L), np.array(E)
    dL = np.linalg.norm(L - L[0], axis=1).max()/np.linalg.norm(L[0])
    dE = abs(E - E[0]).max()/E[0]
    turn = np.linalg.norm(rot[-1])
    check(a.name + ".angularMomentum", dL < a.tol and turn > 1,
          "largest change of the angular momentum %.2g of |L| = %.4g N m s over %d steps, turned %.2f rad (limit %g)"
          % (dL, np.linalg.norm(L[0]), len(t), turn, a.tol))
    check(a.name + ".energy", dE < a.tol,
          "largest change of the kinetic energy %.2g of %.4g J (limit %g)" % (dE, E[0], a.tol))


def particleVelocities(path):
    """The velocities of an ASCII lagrangian/particles/U"""
    s = open(path).read()
    m = re.search(r"\n(\d+)\s*\n\(", s)
    v = re.findall(r"\(([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)\)", s[m.end() - 1:])
    if len(v) != int(m.group(1)):
        raise ValueError("%s: %d velocities of %s" % (path, len(v), m.group(1)))
    return np.array(v, float)


def momentum(a):
    """Vertical momentum of body and water against gravity and the bed's force:
    P(T) - P(0) = int_0^T (F_bed - W) dt, P = M V_body + m_p sum v_p (the
    particles' mass m_p = rho V_water/N), W = (M + rho V_water) g, F_bed the
    integral of p over the bed (postProcessing/bed) plus the hydrostatic half
    cell rho g dx/2 between the cells' centres and the bed (at a free-slip
    wall the normal acceleration is zero, so dp/dn = -rho g there). The
    residual is given as a fraction of |M - rho V_body| g T, the impulse of
    the body's weight less its buoyancy that the coupling has to pass between
    body and water"""
    d = body(a.case, a.body)
    M, Vb = massVolume(a.case, a.body)
    f = np.loadtxt(os.path.join(a.case, "postProcessing/bed/0/surfaceFieldValue.dat"), comments="#")
    g = 9.81
    Fbed = f[:, 1] + a.rho*g*a.dx/2*a.bedArea
    dt = np.diff(np.concatenate([[0.0], f[:, 0]]))
    T = float(a.end)
    up = particleVelocities(os.path.join(a.case, a.end, "lagrangian/particles/U"))
    P = M*d[np.argmin(abs(d[:, 0] - T)), 6] + a.rho*a.water/a.particles*up[:, 1].sum()
    W = (M + a.rho*a.water)*g
    impulse = ((Fbed - W)*dt)[f[:, 0] <= T + 1e-9].sum()
    scale = abs(M - a.rho*Vb)*g*T
    r = abs(P - impulse)/scale
    check(a.name, len(up) == a.particles and r < a.tol,
          "to t = %g s: momentum change %.4f N s, impulse of bed force less weight %.4f N s;"
          " residual %.3f of the body's net weight impulse %.3f N s (limit %g)"
          % (T, P, impulse, r, scale, a.tol))
    if a.viscousAgainstMotion:
        # the viscous force's impulse (column FvY) against the body's
        # vertical velocity at the end
        tb = d[:, 0]
        Iv = (d[:, 18]*np.diff(np.concatenate([[0.0], tb])))[tb <= T + 1e-9].sum()
        Vend = d[np.argmin(abs(tb - T)), 6]
        check(a.name + ".drag", Iv*Vend < 0,
              "viscous impulse on the body %.4f N s against its velocity %.3f m/s" % (Iv, Vend))


def refused(a):
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    from refusal import refused as refusedLog
    check(a.name, *refusedLog(a.case, a.phrases))


def polygonBelow(pts, level):
    """Area of the polygon pts (x, y) below y = level (one half-plane clip)"""
    out = []
    for i in range(len(pts)):
        a, b = pts[i - 1], pts[i]
        if (a[1] < level) != (b[1] < level):
            t = (level - a[1])/(b[1] - a[1])
            out.append((a[0] + t*(b[0] - a[0]), level))
        if b[1] < level:
            out.append(b)
    if len(out) < 3:
        return 0.0
    return 0.5*abs(sum(out[i][0]*out[i - 1][1] - out[i - 1][0]*out[i][1] for i in range(len(out))))


def bodyPolygon(case):
    """The points of the (single) polygon body of constant/bodies"""
    text = open(os.path.join(case, "constant", "bodies")).read()
    block = re.search(r"points\s*\((.*?)\)\s*;", text, re.S).group(1)
    return [(float(x), float(y)) for x, y, z in re.findall(r"\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\)", block)]


def waterArea(case, dx, ppc):
    """The water's area of the 2D tank: its particles after the bodies
    removed theirs (the first step's count in the log), dx^2/ppc each"""
    log = open(os.path.join(case, "log.picinFoam")).read()
    return int(re.search(r"^Particles: (\d+)", log, re.M).group(1))*dx*dx/ppc


def archimedes(a):
    """A 2D polygon body in a tank of width a.width: free in heave, its
    mean centre height after a.settle against Archimedes' equilibrium
    (the level raised by its submerged area); held fixed, the mean fluid
    force against rho g V_submerged below the still water level a.level
    (where the far pressure puts it: the particles removed from the cut
    cells, round(f N) of N, differ from the body's area by a particle or
    two, 0.3% of the submerged area in this tank)"""
    d = body(a.case, a.body)
    t, y, Fy = d[:, 0], d[:, 2], d[:, 9]
    pts = bodyPolygon(a.case)
    area = polygonBelow(pts, 1e30)
    M, V = massVolume(a.case, a.body)
    thickness = V/area
    Vw = waterArea(a.case, a.dx, a.ppc)
    late = t >= a.settle
    if a.fixed:
        level = a.level
        B = a.rho*9.81*polygonBelow(pts, level)*thickness
        F = Fy[late].mean()
        err = F/B - 1
        check(a.name + ".force", abs(err) < a.tol,
              "mean fluid force %.6g N over t >= %g s, rho g V_submerged %.6g N (water level %.6f m):"
              " %+.4f%% (limit %g%%)" % (F, a.settle, B, level, 100*err, 100*a.tol))
        return
    sub = M/(a.rho*thickness)
    level = (Vw + sub)/a.width
    lo, hi = -1.0, 1.0    # the body's shift from its initial place
    for i in range(100):
        mid = 0.5*(lo + hi)
        if polygonBelow([(x, yy + mid) for x, yy in pts], level) > sub: lo = mid
        else: hi = mid
    cy = sum(yy for x, yy in pts)/len(pts)   # the centre of a regular polygon or box
    yEq = cy + lo
    ym = y[late].mean()
    off = (ym - yEq)/a.dx
    check(a.name + ".draft", abs(off) < a.cells,
          "mean centre %.6f m over t >= %g s (range %.3g cells), Archimedes' equilibrium %.6f m (water level %.6f m):"
          " %+.3f cells (limit %g)" % (ym, a.settle, (y[late].max() - y[late].min())/a.dx, yEq, level, off, a.cells))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("floating")
    for k in ("name", "case", "body"): p.add_argument(k)
    p.add_argument("--centre", type=float, required=True); p.add_argument("--draft", type=float, required=True)
    p.add_argument("--steps", type=int, default=2000)
    p = sub.add_parser("heave")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("centre", "draft", "width", "depth", "x1", "x2"):
        p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--rho", type=float, default=1000.0)
    p.add_argument("--nx", type=int, default=100); p.add_argument("--ny", type=int, default=44)
    p = sub.add_parser("pitch")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("draft", "height", "width", "depth", "x1", "x2"):
        p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--rho", type=float, default=1000.0)
    p.add_argument("--nx", type=int, default=100); p.add_argument("--ny", type=int, default=38)
    p = sub.add_parser("sinking")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("half", "lower", "upper"): p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--bed", type=float, default=0.0)
    p.add_argument("--rho", type=float, default=1000.0)
    p = sub.add_parser("stable")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("height", "end"): p.add_argument("--" + k, type=float, required=True)
    p = sub.add_parser("friction")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("force", "muW", "accel"): p.add_argument("--" + k, type=float, required=True)
    p = sub.add_parser("held")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("muW", "threshold", "mass"): p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--slides", action="store_true")
    p = sub.add_parser("moment")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("moment", "inertia"): p.add_argument("--" + k, type=float, required=True)
    p = sub.add_parser("moment3D")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("moment", "inertia"): p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--axis", type=int, required=True)
    p = sub.add_parser("spin3D")
    for k in ("name", "case", "body"): p.add_argument(k)
    p.add_argument("--inertia0", type=float, nargs=3, required=True)
    p.add_argument("--tol", type=float, required=True)
    p = sub.add_parser("momentum")
    for k in ("name", "case", "body", "end"): p.add_argument(k)
    for k in ("rho", "dx", "bedArea", "water", "tol"): p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--particles", type=int, required=True)
    p.add_argument("--viscousAgainstMotion", action="store_true")
    p = sub.add_parser("archimedes")
    for k in ("name", "case", "body"): p.add_argument(k)
    for k in ("width", "dx", "settle"): p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--ppc", type=int, default=4); p.add_argument("--rho", type=float, default=1000.0)
    p.add_argument("--fixed", action="store_true"); p.add_argument("--level", type=float, default=0.4)
    p.add_argument("--tol", type=float, default=0.005); p.add_argument("--cells", type=float, default=0.1)
    p = sub.add_parser("refused"); p.add_argument("name"); p.add_argument("case")
    p.add_argument("phrases", nargs="+")
    a = ap.parse_args()
    {"floating": floating, "heave": heave, "pitch": pitch, "sinking": sinking, "stable": stable,
     "friction": friction, "held": held, "moment": moment, "moment3D": moment3D, "spin3D": spin3D,
     "momentum": momentum, "refused": refused, "archimedes": archimedes}[a.cmd](a)
    sys.exit(1 if nFail else 0)


if __name__ == "__main__":
    main()
