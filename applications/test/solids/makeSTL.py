#!/usr/bin/env python3
"""Write a closed ASCII STL (or, for OUT ending in .obj, a Wavefront OBJ,
which keeps double precision where STL keeps single): a 2D polygon in the
x-y plane extruded over z0 <= z <= z1, optionally rotated about a point in
the plane.

    makeSTL.py OUT "x0 y0, x1 y1, ..." --z Z0 Z1 [--rotate DEG --about X Y]
    makeSTL.py --print-rotated "x0 y0, ..." --rotate DEG --about X Y

The polygon's corners go round it in either order (it is made
counter-clockwise, so that the triangles face outwards). --print-rotated
prints the rotated corners as an OpenFOAM points list, for a polygon solid
of the same shape.
"""
import argparse
import math


def parse(text):
    return [tuple(float(v) for v in p.split()) for p in text.split(",")]


def rotate(pts, deg, about):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    ax, ay = about
    return [(ax + c * (x - ax) - s * (y - ay), ay + s * (x - ax) + c * (y - ay))
            for x, y in pts]


def area(pts):
    return 0.5 * sum(pts[i][0] * pts[(i + 1) % len(pts)][1]
                     - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts)))


def facet(f, a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    m = math.sqrt(sum(x * x for x in n)) or 1.0
    f.write("facet normal %.17g %.17g %.17g\n  outer loop\n" % tuple(x / m for x in n))
    for p in (a, b, c):
        f.write("    vertex %.17g %.17g %.17g\n" % p)
    f.write("  endloop\nendfacet\n")


def write_obj(out, pts, z0, z1):
    n = len(pts)
    with open(out, "w") as f:
        for z in (z0, z1):
            for x, y in pts:
                f.write("v %.17g %.17g %.17g\n" % (x, y, z))
        for i in range(n):
            j = (i + 1) % n
            # 1-based: bottom ring 1..n, top ring n+1..2n
            f.write("f %d %d %d\n" % (i + 1, j + 1, n + j + 1))
            f.write("f %d %d %d\n" % (i + 1, n + j + 1, n + i + 1))
        for i in range(1, n - 1):
            f.write("f %d %d %d\n" % (n + 1, n + i + 1, n + i + 2))
            f.write("f %d %d %d\n" % (1, i + 2, i + 1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", nargs="?")
    ap.add_argument("points")
    ap.add_argument("--z", nargs=2, type=float, default=[-1.0, 1.0])
    ap.add_argument("--rotate", type=float, default=0.0)
    ap.add_argument("--about", nargs=2, type=float, default=[0.0, 0.0])
    ap.add_argument("--print-rotated", action="store_true")
    a = ap.parse_args()

    pts = rotate(parse(a.points), a.rotate, a.about)
    if area(pts) < 0:
        pts = pts[::-1]
    if a.print_rotated:
        print("(" + " ".join("(%.17g %.17g 0)" % p for p in pts) + ")")
        return

    z0, z1 = a.z
    n = len(pts)
    if a.out.endswith(".obj"):
        write_obj(a.out, pts, z0, z1)
        return
    with open(a.out, "w") as f:
        f.write("solid extruded\n")
        for i in range(n):
            (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % n]
            facet(f, (x0, y0, z0), (x1, y1, z0), (x1, y1, z1))
            facet(f, (x0, y0, z0), (x1, y1, z1), (x0, y0, z1))
        # Caps: fans from the first corner (convex polygons)
        for i in range(1, n - 1):
            facet(f, pts[0] + (z1,), pts[i] + (z1,), pts[i + 1] + (z1,))
            facet(f, pts[0] + (z0,), pts[i + 1] + (z0,), pts[i] + (z0,))
        f.write("endsolid extruded\n")


if __name__ == "__main__":
    main()
