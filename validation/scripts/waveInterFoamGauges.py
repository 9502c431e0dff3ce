#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Convert interFoam free-surface output to the waveGauges format.

The output file is the one picinFoam's waveGauges function object writes
(see waveAnalysis.py): surface elevation eta above a given still water level
(SWL) at each gauge, one row per time.

    waveInterFoamGauges.py interfaceHeight PATH --swl SWL [--name NAME]
                           [--up {0,1,2}] -o OUT
    waveInterFoamGauges.py sets PATH --swl SWL [--name NAME] [--sets S ...]
                           [--alpha alpha.water] [--up {0,1,2}] -o OUT

PATH is a case directory (then --name is the function object's name, i.e.
postProcessing/NAME) or the function object's output directory itself.
Output of restarted runs (several start-time directories) is joined; where
segments overlap the later one wins. Files may be gzipped (name.gz).

interfaceHeight
    The interfaceHeight function object (OpenFOAM-dev/.org since version 5,
    OpenFOAM.com since v2006; it is NOT part of OpenFOAM v1912) writes
    postProcessing/NAME/<startTime>/height.dat:
        # Location 0    : (x y z)      one line per location
        # hB            : Interface height above the boundary
        # hL            : Interface height above the location
        # Location      0 ...
        # Time          hB  hL  ...
        <time>  hB_0 hL_0  hB_1 hL_1 ...
    hB is the integral of alpha along the ray through the location in the
    direction of gravity (or `direction`), i.e. the liquid depth above the
    lowest boundary; hL = hB - (height of the location above that
    boundary). The interface point is location + hL * up, so
        eta = location[up] + hL - SWL.
    Gauge positions are the locations.

sets (what v1912 offers)
    A `sets` function object (libs (sampling); setFormat raw; fields
    (alpha.water ...)) sampling vertical lines writes
    postProcessing/NAME/<time>/<set>_<scalar fields>.xy, one directory per
    sampled time, columns: coordinate(s) then the scalar fields in the order
    of the file name. The coordinate is z for `axis z`, x y z for `axis
    xyz`, the distance from `start` for `axis distance` (start and end are
    then read from system/controlDict). The line must start in the water
    and end in the air; with zs the first sampled point,
        eta = zs + integral(clip(alpha, 0, 1) dz) - SWL
    (trapezoidal rule on the sampled points: the same integral approach as
    interfaceHeight). Sample with at least 2-3 points per cell. Gauge
    positions: `start` from system/controlDict, else the first sampled
    point (axis xyz), else NaN.

Vertical is z unless --up is given.
"""

import argparse
import os
import re
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from waveAnalysis import write_gauges, _open_text  # noqa: E402

__all__ = ["read_interface_height", "read_sets", "interface_height_to_eta",
           "sets_to_eta", "integrate_alpha", "parse_sets_dict"]

_num_re = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
_loc_re = re.compile(r"^#\s*Location\s+(\d+)\s*:\s*\(([^)]*)\)")


def _time_dirs(fo_dir):
    """Numeric sub-directories of fo_dir as (value, name), sorted."""
    out = []
    for d in os.listdir(fo_dir):
        if _num_re.match(d) and os.path.isdir(os.path.join(fo_dir, d)):
            out.append((float(d), d))
    out.sort()
    return out


def _fo_dir(path, name):
    if name and os.path.isdir(os.path.join(path, "postProcessing", name)):
        return os.path.join(path, "postProcessing", name)
    if _time_dirs(path):
        return path
    raise SystemExit("%s: no postProcessing/%s and no time directories"
                     % (path, name))


def _latest_wins(t, rows):
    """Drop earlier rows overlapping a later (restarted) segment."""
    keep = np.zeros(len(t), dtype=bool)
    tmin = np.inf
    for i in range(len(t) - 1, -1, -1):
        if t[i] < tmin:
            keep[i] = True
            tmin = t[i]
    return t[keep], rows[keep]


# --------------------------------------------------------------------------
# interfaceHeight
# --------------------------------------------------------------------------

def read_interface_height(fo_dir, filename="height.dat"):
    """Read all <time>/height.dat of an interfaceHeight function object.

    Returns (t[nt], hB[nt, nl], hL[nt, nl], locations[nl, 3]).
    """
    locs = {}
    ts, rows = [], []
    ncol = None
    found = False
    for _, d in _time_dirs(fo_dir):
        p = os.path.join(fo_dir, d, filename)
        if not (os.path.exists(p) or os.path.exists(p + ".gz")):
            continue
        found = True
        with _open_text(p) as f:
            for line in f:
                s = line.strip()
                if not s:
                    continue
                if s.startswith("#"):
                    m = _loc_re.match(s)
                    if m:
                        locs[int(m.group(1))] = [
                            float(v) for v in m.group(2).split()]
                    continue
                try:
                    vals = [float(v) for v in s.split()]
                except ValueError:
                    continue
                if ncol is None:
                    ncol = len(vals)
                if len(vals) != ncol:
                    continue
                ts.append(vals[0])
                rows.append(vals[1:])
    if not found:
        raise SystemExit("%s: no */%s" % (fo_dir, filename))
    if not rows:
        raise SystemExit("%s: no data rows" % fo_dir)
    t, data = _latest_wins(np.array(ts), np.array(rows))
    if data.shape[1] % 2:
        raise SystemExit("%s: odd number of height columns" % fo_dir)
    nl = data.shape[1] // 2
    locations = np.full((nl, 3), np.nan)
    for i, v in locs.items():
        if i < nl and len(v) == 3:
            locations[i] = v
    return t, data[:, 0::2], data[:, 1::2], locations


def interface_height_to_eta(hL, locations, swl, up=2):
    """eta = location[up] + hL - swl for every location (column)."""
    return locations[None, :, up] + np.asarray(hL) - swl


# --------------------------------------------------------------------------
# sets
# --------------------------------------------------------------------------

def _strip_comments(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)


def parse_sets_dict(controlDict):
    """{setName: {"axis": str, "start": [3], "end": [3]}} for every
    sub-dictionary of controlDict holding `start`, `end` and `axis`.
    Returns {} if the file cannot be read. Only plain entries are
    understood (no #include, no $variables)."""
    try:
        with _open_text(controlDict) as f:
            text = _strip_comments(f.read())
    except OSError:
        return {}
    out = {}
    vec = r"\(\s*([^()]*?)\s*\)"
    for m in re.finditer(r"([A-Za-z_][\w.:-]*)\s*\{([^{}]*)\}", text):
        name, body = m.group(1), m.group(2)
        ms = re.search(r"\bstart\s+" + vec + r"\s*;", body)
        me = re.search(r"\bend\s+" + vec + r"\s*;", body)
        ma = re.search(r"\baxis\s+(\w+)\s*;", body)
        if not (ms and me and ma):
            continue
        try:
            start = [float(v) for v in ms.group(1).split()]
            end = [float(v) for v in me.group(1).split()]
        except ValueError:
            continue
        if len(start) == 3 and len(end) == 3:
            out[name] = {"axis": ma.group(1), "start": start, "end": end}
    return out


def _set_file(tdir, set_name, alpha):
    """(path, column of alpha among the fields) of a set's scalar file."""
    pre = set_name + "_"
    for fn in sorted(os.listdir(tdir)):
        base = fn[:-3] if fn.endswith(".gz") else fn
        if not (base.startswith(pre) and base.endswith(".xy")):
            continue
        fields = base[len(pre):-3]
        if fields == alpha:
            return os.path.join(tdir, fn), 0
        if fields.startswith(alpha + "_"):
            return os.path.join(tdir, fn), 0
        key = "_" + alpha
        if fields.endswith(key) or (key + "_") in fields:
            # field names before alpha are assumed free of underscores
            i = fields.index(key)
            return os.path.join(tdir, fn), fields[:i].count("_") + 1
    return None, None


def _read_columns(path):
    rows = []
    with _open_text(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            try:
                rows.append([float(v) for v in s.split()])
            except ValueError:
                continue
    if not rows:
        return np.zeros((0, 0))
    n = min(len(r) for r in rows)
    return np.array([r[:n] for r in rows])


def integrate_alpha(z, alpha):
    """z[0] + integral of clip(alpha, 0, 1) dz over the sampled points
    (sorted by z): the interface height for a line starting in the water
    and ending in the air."""
    z = np.asarray(z, dtype=float)
    a = np.clip(np.asarray(alpha, dtype=float), 0.0, 1.0)
    o = np.argsort(z)
    z, a = z[o], a[o]
    if len(z) < 2:
        return float("nan")
    return z[0] + float(np.sum(0.5 * np.diff(z) * (a[1:] + a[:-1])))


def read_sets(fo_dir, set_names=None, alpha="alpha.water", set_info=None,
              up=2):
    """Interface heights (absolute vertical coordinate) from sets output.

    set_info: {name: {"axis", "start", "end"}} (parse_sets_dict); sets not
    in it must have axis z (up) or xyz. Returns (t[nt], zint[nt, ns],
    positions[ns, 3], names).
    """
    set_info = set_info or {}
    tdirs = _time_dirs(fo_dir)
    if not tdirs:
        raise SystemExit("%s: no time directories" % fo_dir)
    if set_names is None:
        names = set()
        for _, d in tdirs[:10]:
            for fn in os.listdir(os.path.join(fo_dir, d)):
                base = fn[:-3] if fn.endswith(".gz") else fn
                if base.endswith(".xy") and ("_" + alpha) in base:
                    names.add(base[:base.index("_" + alpha)])
        order = list(set_info.keys())
        set_names = sorted(names, key=lambda s: (
            order.index(s) if s in order else len(order), s))
    if not set_names:
        raise SystemExit("%s: no sets with field %s" % (fo_dir, alpha))
    ns = len(set_names)
    t = np.array([v for v, _ in tdirs])
    zint = np.full((len(t), ns), np.nan)
    positions = np.full((ns, 3), np.nan)
    warned = set()
    for j, name in enumerate(set_names):
        info = set_info.get(name)
        if info is not None:
            positions[j] = info["start"]
        for it, (_, d) in enumerate(tdirs):
            p, col = _set_file(os.path.join(fo_dir, d), name, alpha)
            if p is None:
                continue
            data = _read_columns(p)
            if data.size == 0:
                continue
            axis = info["axis"] if info else None
            if axis is None:
                # guess: 1 coordinate column unless ncol says xyz
                axis = "xyz" if data.shape[1] >= 4 + col else "z"
                if name not in warned:
                    warnings.warn("set %s not found in controlDict: assuming "
                                  "axis %s" % (name, axis))
                    warned.add(name)
            if axis == "xyz":
                zc, a = data[:, up], data[:, 3 + col]
                if not np.all(np.isfinite(positions[j])):
                    positions[j] = data[0, :3]
            elif axis == "distance":
                if info is None:
                    raise SystemExit("set %s: axis distance needs start/end "
                                     "from controlDict" % name)
                s0 = np.array(info["start"])
                e0 = np.array(info["end"])
                dirv = (e0 - s0) / np.linalg.norm(e0 - s0)
                zc = s0[up] + data[:, 0] * dirv[up]
                a = data[:, 1 + col]
            elif axis in ("x", "y", "z"):
                if "xyz".index(axis) != up:
                    raise SystemExit("set %s: axis %s is not vertical"
                                     % (name, axis))
                zc, a = data[:, 0], data[:, 1 + col]
            else:
                raise SystemExit("set %s: axis %s not supported (use z, xyz "
                                 "or distance)" % (name, axis))
            if a[np.argmin(zc)] < 0.5 and (name, "bottom") not in warned:
                warnings.warn("set %s: lowest sample not in the water at "
                              "t = %s" % (name, d))
                warned.add((name, "bottom"))
            if a[np.argmax(zc)] > 0.5 and (name, "top") not in warned:
                warnings.warn("set %s: highest sample not in the air at "
                              "t = %s" % (name, d))
                warned.add((name, "top"))
            zint[it, j] = integrate_alpha(zc, a)
    return t, zint, positions, list(set_names)


def sets_to_eta(zint, swl):
    return np.asarray(zint) - swl


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def main(argv=None):
    p = argparse.ArgumentParser(
        prog="waveInterFoamGauges.py",
        description="interFoam interfaceHeight or sets output -> waveGauges "
        "format (eta above the still water level).")
    sub = p.add_subparsers(dest="mode")
    sub.required = True
    for mode in ("interfaceHeight", "sets"):
        s = sub.add_parser(mode)
        s.add_argument("path", help="case directory or function object "
                       "output directory")
        s.add_argument("--name", default=mode if mode == "sets"
                       else "interfaceHeight1",
                       help="function object name (postProcessing/NAME)")
        s.add_argument("--swl", type=float, required=True,
                       help="still water level (vertical coordinate)")
        s.add_argument("--up", type=int, default=2, choices=(0, 1, 2),
                       help="vertical component (default 2, z)")
        s.add_argument("-o", "--out", required=True)
        if mode == "sets":
            s.add_argument("--sets", nargs="+", help="set names (default: "
                           "all with the alpha field)")
            s.add_argument("--alpha", default="alpha.water")
            s.add_argument("--controlDict", help="default: "
                           "CASE/system/controlDict")
    a = p.parse_args(argv)
    fo = _fo_dir(a.path, a.name)
    if a.mode == "interfaceHeight":
        t, hB, hL, locs = read_interface_height(fo)
        if not np.all(np.isfinite(locs)):
            raise SystemExit("%s: locations missing from the header" % fo)
        eta = interface_height_to_eta(hL, locs, a.swl, a.up)
        write_gauges(a.out, t, eta, locs, a.swl,
                     source="interFoam interfaceHeight %s" % fo)
        ng = len(locs)
    else:
        cd = a.controlDict
        if cd is None:
            case = a.path if os.path.isdir(os.path.join(a.path, "system")) \
                else os.path.dirname(os.path.dirname(os.path.abspath(fo)))
            cd = os.path.join(case, "system", "controlDict")
        info = parse_sets_dict(cd)
        t, zint, pos, names = read_sets(fo, a.sets, a.alpha, info, a.up)
        ok = np.any(np.isfinite(zint), axis=1)
        write_gauges(a.out, t[ok], sets_to_eta(zint[ok], a.swl), pos, a.swl,
                     source="interFoam sets %s: %s" % (fo, " ".join(names)))
        t = t[ok]
        ng = len(names)
    print("wrote %s: %d gauges, %d times, t = %g ... %g"
          % (a.out, ng, len(t), t[0], t[-1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
