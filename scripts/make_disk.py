#!/usr/bin/env python3
"""Writes a triangulated unit disk as OFF: concentric rings of points with spacing h, zipped ring
to ring into triangles, all counter-clockwise seen from +z. Pure Python, deterministic.

  python3 scripts/make_disk.py --rings 69 --out examples/disk/disk.off

Ring j (j = 0..rings) has radius j / rings and max(1, round(2 pi j)) points (ring 0 is the
centre); odd rings are rotated by half a point spacing so no radial line runs through the mesh.
The vertex count is about pi rings^2 (69 rings: 15k vertices, h = 0.0145).
"""
import argparse
import math


def ring_points(rings):
    """(points, ring_start, ring_count): the points (x, y) ring by ring."""
    points, start, count = [], [], []
    for j in range(rings + 1):
        n = max(1, round(2 * math.pi * j))
        offset = 0.5 if j % 2 else 0.0
        start.append(len(points))
        count.append(n)
        r = j / rings
        for k in range(n):
            t = 2 * math.pi * (k + offset) / n if j else 0.0
            points.append((r * math.cos(t), r * math.sin(t)))
    return points, start, count


def orient_ccw(points, tri):
    a, b, c = (points[i] for i in tri)
    cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return tri if cross > 0 else (tri[0], tri[2], tri[1])


def zip_rings(points, sa, na, sb, nb, oa, ob):
    """Triangles between an inner ring (start sa, na points, offset oa) and the next outer one."""
    tris = []
    if na == 1:
        for l in range(nb):
            tris.append((sa, sb + l, sb + (l + 1) % nb))
        return tris
    i = l = 0
    while i < na or l < nb:
        next_inner = (i + 1 + oa) / na
        next_outer = (l + 1 + ob) / nb
        if l < nb and (i == na or next_outer <= next_inner):
            tris.append((sa + i % na, sb + l % nb, sb + (l + 1) % nb))
            l += 1
        else:
            tris.append((sa + i % na, sb + l % nb, sa + (i + 1) % na))
            i += 1
    return tris


def disk(rings):
    points, start, count = ring_points(rings)
    tris = []
    for j in range(rings):
        oa = 0.5 if j % 2 else 0.0
        ob = 0.5 if (j + 1) % 2 else 0.0
        tris += zip_rings(points, start[j], count[j], start[j + 1], count[j + 1], oa, ob)
    return points, [orient_ccw(points, t) for t in tris]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rings", type=int, default=69, help="rings outside the centre (h = 1/rings)")
    ap.add_argument("--out", required=True, help="OFF file to write")
    args = ap.parse_args()
    if args.rings < 1:
        raise SystemExit("make_disk.py: --rings must be >= 1")
    points, tris = disk(args.rings)
    with open(args.out, "w") as f:
        f.write("OFF\n")
        f.write(f"{len(points)} {len(tris)} 0\n")
        for x, y in points:
            f.write(f"{x:.15g} {y:.15g} 0\n")
        for a, b, c in tris:
            f.write(f"3 {a} {b} {c}\n")


if __name__ == "__main__":
    main()
