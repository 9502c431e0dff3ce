#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Small reader for ASCII OpenFOAM case output (interFoam or picinFoam).

Only numpy is needed: the mesh is read from constant/polyMesh (points, faces,
owner, neighbour) and the cell centres and volumes are computed here, the way
OpenFOAM's primitiveMesh does it (faces split into triangles about their
average point, cells into pyramids about the average of their face centres).
Files may be gzipped (name.gz). Binary output is not supported.

    from foamCase import FoamCase
    case = FoamCase("tutorials/damBreakMartinMoyce/interFoam")
    for t, name in case.times():
        alpha = case.read_field(name, "alpha.water")
    C, V = case.cell_centres, case.cell_volumes

Run as a script for a quick look:  foamCase.py CASE [FIELD]
"""

import gzip
import os
import re
import sys

import numpy as np

__all__ = ["FoamCase", "read_foam_file", "parse_internal_field"]

_comment_re = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_number_re = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def read_foam_file(path):
    """Text of an OpenFOAM file (path or path.gz) with comments removed."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path = path + ".gz"
    if path.endswith(".gz"):
        with gzip.open(path, "rt") as f:
            text = f.read()
    else:
        with open(path) as f:
            text = f.read()
    if re.search(r"format\s+binary\s*;", text[:2000]):
        raise ValueError("%s: binary format is not supported" % path)
    return _comment_re.sub(" ", text)


def _strip_header(text):
    """Text after the FoamFile { ... } header."""
    m = re.search(r"\bFoamFile\s*\{", text)
    if not m:
        return text
    depth, i = 1, m.end()
    while depth and i < len(text):
        c = text[i]
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        i += 1
    return text[i:]


def _header_entry(text, key):
    m = re.search(r"\b%s\s+([^;]*);" % key, text[:3000])
    return m.group(1).strip() if m else None


def _matching_paren(text, start):
    """Index of the ')' closing the '(' at text[start]."""
    depth = 0
    for i in range(start, len(text)):
        c = text[i]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return i
    raise ValueError("unbalanced parentheses")


def _parse_list(text, pos, ncomp):
    """Parse an ASCII List<scalar|vector|...> starting at text[pos:].

    Accepts  N ( v v ... ),  N{v}  and  ( v ... ) without a size.
    Returns (array, end position)."""
    m = re.compile(r"\s*(\d+)?\s*([({])").match(text, pos)
    if not m:
        raise ValueError("no list at position %d" % pos)
    n = int(m.group(1)) if m.group(1) else None
    if m.group(2) == "{":
        end = text.index("}", m.end())
        vals = np.array(text[m.end():end].replace("(", " ").replace(")", " ")
                        .split(), dtype=float)
        arr = np.tile(vals, (n, 1)) if ncomp > 1 else np.full(n, vals[0])
        return arr, end + 1
    open_ = m.end() - 1
    if ncomp == 1:
        end = text.index(")", open_)
    else:
        end = _matching_paren(text, open_)
    body = text[open_ + 1:end]
    if ncomp > 1:
        body = body.replace("(", " ").replace(")", " ")
    vals = np.array(body.split(), dtype=float)
    if ncomp > 1:
        vals = vals.reshape(-1, ncomp)
    if n is not None and len(vals) != n:
        raise ValueError("list size %d, read %d values" % (n, len(vals)))
    return vals, end + 1


_ncomp = {"scalar": 1, "vector": 3, "symmTensor": 6, "tensor": 9,
          "sphericalTensor": 1}


def parse_internal_field(text, ncells=None):
    """internalField of a vol*Field (comments already removed).

    Returns a numpy array (ncells,) or (ncells, ncomp); a uniform value needs
    ncells to be expanded (otherwise the bare value is returned)."""
    body = _strip_header(text)
    m = re.search(r"\binternalField\s+(uniform|nonuniform)\s*", body)
    if not m:
        raise ValueError("no internalField")
    pos = m.end()
    if m.group(1) == "uniform":
        end = body.index(";", pos)
        raw = body[pos:end].replace("(", " ").replace(")", " ").split()
        vals = np.array(raw, dtype=float)
        if ncells is None:
            return vals[0] if len(vals) == 1 else vals
        if len(vals) == 1:
            return np.full(ncells, vals[0])
        return np.tile(vals, (ncells, 1))
    mt = re.compile(r"List<(\w+)>\s*").match(body, pos)
    if not mt:
        raise ValueError("nonuniform internalField without List<type>")
    ncomp = _ncomp.get(mt.group(1), 1)
    vals, _ = _parse_list(body, mt.end(), ncomp)
    return vals


def _read_label_list(path):
    text = _strip_header(read_foam_file(path))
    m = re.search(r"\d+\s*\(", text)
    if not m:
        # "0()" or N{value}
        vals, _ = _parse_list(text, 0, 1)
        return vals.astype(np.int64)
    open_ = text.index("(", m.start())
    end = text.index(")", open_)
    n = int(text[m.start():open_])
    vals = np.array(text[open_ + 1:end].split(), dtype=np.int64)
    if len(vals) != n:
        raise ValueError("%s: size %d, read %d" % (path, n, len(vals)))
    return vals


def _read_points(path):
    text = _strip_header(read_foam_file(path))
    m = re.search(r"\d+\s*\(", text)
    vals, _ = _parse_list(text, m.start(), 3)
    return vals


def _read_faces(path):
    """Faces as (offsets, flat point labels)."""
    raw = read_foam_file(path)
    cls = _header_entry(raw, "class") or "faceList"
    text = _strip_header(raw)
    if cls == "faceCompactList":
        lists = []
        pos = 0
        for _ in range(2):
            m = re.compile(r"\s*(\d+)\s*\(").match(text, pos)
            open_ = m.end() - 1
            end = text.index(")", open_)
            lists.append(np.array(text[open_ + 1:end].split(), dtype=np.int64))
            pos = end + 1
        return lists[0], lists[1]
    m = re.search(r"(\d+)\s*\(", text)
    nfaces = int(m.group(1))
    open_ = m.end() - 1
    end = text.rindex(")")
    flat = np.array(text[open_ + 1:end].replace("(", " ").replace(")", " ")
                    .split(), dtype=np.int64)
    # Fast path: all faces quads, "4(a b c d)"
    if len(flat) == 5 * nfaces and np.all(flat[::5] == 4):
        labels = flat.reshape(nfaces, 5)[:, 1:].ravel()
        return np.arange(0, 4 * nfaces + 1, 4), labels
    offsets = np.empty(nfaces + 1, dtype=np.int64)
    keep = np.ones(len(flat), dtype=bool)
    i = 0
    offsets[0] = 0
    for f in range(nfaces):
        k = flat[i]
        keep[i] = False
        offsets[f + 1] = offsets[f] + k
        i += k + 1
    if i != len(flat):
        raise ValueError("%s: could not parse faces" % path)
    return offsets, flat[keep]


class FoamCase:
    """An OpenFOAM case directory with ASCII output."""

    def __init__(self, path="."):
        self.path = os.path.abspath(path)
        if not os.path.isdir(os.path.join(self.path, "system")):
            raise ValueError("%s: not a case (no system/)" % path)
        self._mesh = None

    # ----------------------------------------------------------------- times
    def times(self, include_zero=True):
        """Sorted list of (time value, directory name)."""
        out = []
        for name in os.listdir(self.path):
            if not _number_re.match(name):
                continue
            if not os.path.isdir(os.path.join(self.path, name)):
                continue
            t = float(name)
            if t == 0.0 and not include_zero:
                continue
            out.append((t, name))
        out.sort()
        return out

    def has_field(self, time_name, field):
        p = os.path.join(self.path, time_name, field)
        return os.path.exists(p) or os.path.exists(p + ".gz")

    # ---------------------------------------------------------------- fields
    def read_field(self, time_name, field):
        """internalField of a volScalarField / volVectorField as numpy."""
        if not isinstance(time_name, str):
            time_name = self._time_name(time_name)
        text = read_foam_file(os.path.join(self.path, time_name, field))
        return parse_internal_field(text, self.n_cells)

    def _time_name(self, t):
        for tv, name in self.times():
            if abs(tv - t) <= 1e-12 * max(1.0, abs(t)):
                return name
        raise ValueError("no time directory %g" % t)

    def read_g(self, default=(0.0, -9.81, 0.0)):
        """Gravity vector from constant/g."""
        p = os.path.join(self.path, "constant", "g")
        if not (os.path.exists(p) or os.path.exists(p + ".gz")):
            return np.array(default)
        text = _strip_header(read_foam_file(p))
        m = re.search(r"\bvalue\s*\(([^)]*)\)", text)
        return np.array(m.group(1).split(), dtype=float)

    # ------------------------------------------------------------------ mesh
    def _load_mesh(self):
        if self._mesh is not None:
            return self._mesh
        d = os.path.join(self.path, "constant", "polyMesh")
        pts = _read_points(os.path.join(d, "points"))
        offsets, labels = _read_faces(os.path.join(d, "faces"))
        owner = _read_label_list(os.path.join(d, "owner"))
        neighbour = _read_label_list(os.path.join(d, "neighbour"))
        nfaces = len(offsets) - 1
        ncells = int(max(owner.max(), neighbour.max() if len(neighbour)
                         else -1)) + 1

        # Face centres and area vectors (triangles about the face average)
        sizes = np.diff(offsets)
        fid = np.repeat(np.arange(nfaces), sizes)
        p = pts[labels]
        pavg = np.zeros((nfaces, 3))
        np.add.at(pavg, fid, p)
        pavg /= sizes[:, None]
        # next point of each face point
        local = np.arange(len(labels)) - offsets[fid]
        nxt = offsets[fid] + (local + 1) % sizes[fid]
        p2 = pts[labels[nxt]]
        c = p + p2 + pavg[fid]
        n = np.cross(p2 - p, pavg[fid] - p)
        a = np.linalg.norm(n, axis=1)
        sumN = np.zeros((nfaces, 3))
        sumA = np.zeros(nfaces)
        sumAc = np.zeros((nfaces, 3))
        np.add.at(sumN, fid, n)
        np.add.at(sumA, fid, a)
        np.add.at(sumAc, fid, a[:, None] * c)
        with np.errstate(invalid="ignore", divide="ignore"):
            fc = np.where(sumA[:, None] > 0, sumAc / (3.0 * sumA[:, None]),
                          pavg)
        sf = 0.5 * sumN

        # Cell centres and volumes (pyramids about the face-centre average)
        nint = len(neighbour)
        cEst = np.zeros((ncells, 3))
        nCf = np.zeros(ncells)
        np.add.at(cEst, owner, fc)
        np.add.at(nCf, owner, 1)
        np.add.at(cEst, neighbour, fc[:nint])
        np.add.at(nCf, neighbour, 1)
        cEst /= nCf[:, None]
        pyr3Vol_o = np.einsum("ij,ij->i", sf, fc - cEst[owner])
        pyr3Vol_n = np.einsum("ij,ij->i", sf[:nint],
                              cEst[neighbour] - fc[:nint])
        vol = np.zeros(ncells)
        cc = np.zeros((ncells, 3))
        np.add.at(vol, owner, pyr3Vol_o)
        np.add.at(vol, neighbour, pyr3Vol_n)
        np.add.at(cc, owner, pyr3Vol_o[:, None] *
                  (0.75 * fc + 0.25 * cEst[owner]))
        np.add.at(cc, neighbour, pyr3Vol_n[:, None] *
                  (0.75 * fc[:nint] + 0.25 * cEst[neighbour]))
        with np.errstate(invalid="ignore", divide="ignore"):
            cc = np.where(np.abs(vol)[:, None] > 1e-300, cc / vol[:, None],
                          cEst)
        vol /= 3.0

        # Cell bounding boxes from the points of their faces
        fmin = np.full((nfaces, 3), np.inf)
        fmax = np.full((nfaces, 3), -np.inf)
        np.minimum.at(fmin, fid, p)
        np.maximum.at(fmax, fid, p)
        bbmin = np.full((ncells, 3), np.inf)
        bbmax = np.full((ncells, 3), -np.inf)
        np.minimum.at(bbmin, owner, fmin)
        np.maximum.at(bbmax, owner, fmax)
        np.minimum.at(bbmin, neighbour, fmin[:nint])
        np.maximum.at(bbmax, neighbour, fmax[:nint])

        self._mesh = dict(points=pts, n_cells=ncells, n_faces=nfaces,
                          cell_centres=cc, cell_volumes=vol,
                          cell_min=bbmin, cell_max=bbmax,
                          face_centres=fc, face_areas=sf,
                          owner=owner, neighbour=neighbour)
        return self._mesh

    @property
    def n_cells(self):
        return self._load_mesh()["n_cells"]

    @property
    def points(self):
        return self._load_mesh()["points"]

    @property
    def cell_centres(self):
        """(nCells, 3) cell centroids."""
        return self._load_mesh()["cell_centres"]

    @property
    def cell_volumes(self):
        return self._load_mesh()["cell_volumes"]

    @property
    def cell_bounds(self):
        """(min, max): (nCells, 3) arrays of each cell's bounding box."""
        m = self._load_mesh()
        return m["cell_min"], m["cell_max"]

    @property
    def bounds(self):
        """(min, max) of the mesh points."""
        pts = self.points
        return pts.min(axis=0), pts.max(axis=0)


def _main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    case = FoamCase(argv[1])
    field = argv[2] if len(argv) > 2 else None
    lo, hi = case.bounds
    print("case", case.path)
    print("nCells", case.n_cells)
    print("bounds", " ".join("%g" % v for v in lo), "  ",
          " ".join("%g" % v for v in hi))
    print("volume %.9g" % case.cell_volumes.sum())
    for t, name in case.times():
        line = "time %s" % name
        if field and case.has_field(name, field):
            f = case.read_field(name, field)
            if f.ndim == 1:
                line += "  %s min %g max %g integral %.9g" % (
                    field, f.min(), f.max(), (f * case.cell_volumes).sum())
            else:
                line += "  %s max|.| %g" % (
                    field, np.linalg.norm(f, axis=1).max())
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv))
