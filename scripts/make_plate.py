#!/usr/bin/env python3
"""Writes a plate with a through hole as OFF, triangulated the way a coarse CAD export (STL) is:
long slivers fanned between the hole's polygon and the rectangle. Pure Python, deterministic.

  python3 scripts/make_plate.py --sides 32 --out examples/plate/plate.off

The plate is 4 x 2 x 0.5 (x in [-2, 2], y in [-1, 1], z in [0, 0.5]) with a hole of radius 0.5
on the z axis, the hole an n-gon (--sides). Top and bottom are rings of two triangles between
consecutive rays through the polygon's vertices (three where a ray pair holds a rectangle
corner), the outer walls and the hole's wall one strip of two triangles per segment.
"""
import argparse
import math


def sliver_plate(n):
    """A 4 x 2 x 0.5 plate with a through hole of radius 0.5, triangulated as a coarse CAD export
    (STL) is: the top and bottom each a ring of long triangles from the hole's n-gon to the
    rectangle (rays through the polygon's vertices, the four corners inserted), the walls one
    strip each (272 triangles for n = 32, a quarter of the area in triangles below 10 degrees).
    Returns (vertices, faces), CCW outward."""
    V, F, index = [], [], {}

    def vertex(x, y, z):
        key = (round(x, 12), round(y, 12), z)
        if key not in index:
            index[key] = len(V)
            V.append((x, y, z))
        return index[key]

    def ray(a):  # where the ray from the centre at angle a leaves the rectangle
        c, s = math.cos(a), math.sin(a)
        t = min(2 / abs(c) if abs(c) > 1e-12 else 1e9, 1 / abs(s) if abs(s) > 1e-12 else 1e9)
        return t * c, t * s

    corner_angles = [math.atan2(1, 2), math.pi - math.atan2(1, 2), math.pi + math.atan2(1, 2),
                     2 * math.pi - math.atan2(1, 2)]
    corners = [(2, 1), (-2, 1), (-2, -1), (2, -1)]
    angles = [2 * math.pi * i / n for i in range(n)]
    outer = sorted([(a, ray(a)) for a in angles] + list(zip(corner_angles, corners)))
    for z in (0.0, 0.5):
        for i in range(n):
            a0, a1 = angles[i], angles[i + 1] if i + 1 < n else 2 * math.pi
            hole = [vertex(0.5 * math.cos(a), 0.5 * math.sin(a), z) for a in (a0, a1)]
            rim = [vertex(*ray(a), z) for a in (a0, a1)]
            tris = [(hole[0], rim[0], rim[1]), (hole[0], rim[1], hole[1])]
            for ca, c in zip(corner_angles, corners):
                if a0 < ca < a1:
                    k = vertex(*c, z)
                    tris = [(hole[0], rim[0], k), (hole[0], k, hole[1]), (hole[1], k, rim[1])]
            F += [t if z > 0 else t[::-1] for t in tris]
    for k in range(len(outer)):  # outer walls
        (_, p), (_, q) = outer[k], outer[(k + 1) % len(outer)]
        a0, b0, a1, b1 = vertex(*p, 0.0), vertex(*q, 0.0), vertex(*p, 0.5), vertex(*q, 0.5)
        F += [(a0, b0, b1), (a0, b1, a1)]
    for i in range(n):  # the hole's wall, facing the axis
        p = (0.5 * math.cos(angles[i]), 0.5 * math.sin(angles[i]))
        q = (0.5 * math.cos(angles[(i + 1) % n]), 0.5 * math.sin(angles[(i + 1) % n]))
        a0, b0, a1, b1 = vertex(*p, 0.0), vertex(*q, 0.0), vertex(*p, 0.5), vertex(*q, 0.5)
        F += [(a0, a1, b1), (a0, b1, b0)]
    return V, F


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sides", type=int, default=32, help="sides of the hole's polygon")
    parser.add_argument("--out", required=True, help="output OFF file")
    args = parser.parse_args()
    V, F = sliver_plate(args.sides)
    with open(args.out, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        out.writelines("%.17g %.17g %.17g\n" % v for v in V)
        out.writelines("3 %d %d %d\n" % f for f in F)


if __name__ == "__main__":
    main()
