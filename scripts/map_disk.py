#!/usr/bin/env python3
"""Writes examples/disk's mesh mapped to three other regions bounded by one smooth loop, as OFF
files: an ellipse (x scaled by 2), a slot (two half circles of radius 1 joined by straight sides
of length 2, a radial map) and a cam (r = 1 + 0.3 cos t + 0.1 sin 2t, a radial map). For the disk
seams' measurements (docs/DESIGN.md "Round disks"). Pure Python, deterministic.

  python3 scripts/map_disk.py --out DIR
"""
import argparse
import math
import pathlib

DISK = pathlib.Path(__file__).resolve().parent.parent / "examples" / "disk" / "disk.off"


def read_off(path):
    tokens = path.read_text().split()
    n_vertices, n_faces = int(tokens[1]), int(tokens[2])
    at = 4
    V = [tuple(float(x) for x in tokens[at + 3 * i:at + 3 * i + 3]) for i in range(n_vertices)]
    at += 3 * n_vertices
    F = [tuple(int(x) for x in tokens[at + 4 * i + 1:at + 4 * i + 4]) for i in range(n_faces)]
    return V, F


def slot_radius(t):
    """Distance from the centre to the slot's border along the ray at angle t."""
    x, y = math.cos(t), math.sin(t)
    best = 0.0
    if abs(y) > 1e-12 and abs(x / abs(y)) <= 1:
        best = 1 / abs(y)
    for cx in (1.0, -1.0):  # the half circles of radius 1 around (+-1, 0)
        b, c = -2 * x * cx, cx * cx - 1
        s = (-b + math.sqrt(b * b - 4 * c)) / 2
        if abs(s * x) >= 1:
            best = max(best, s)
    return best


def radial(V, radius):
    return [(x * radius(math.atan2(y, x)), y * radius(math.atan2(y, x)), z) for x, y, z in V]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="output directory")
    out = pathlib.Path(parser.parse_args().out)
    out.mkdir(parents=True, exist_ok=True)
    V, F = read_off(DISK)
    shapes = {
        "ellipse": [(2 * x, y, z) for x, y, z in V],
        "slot": radial(V, slot_radius),
        "cam": radial(V, lambda t: 1 + 0.3 * math.cos(t) + 0.1 * math.sin(2 * t)),
    }
    for name, W in shapes.items():
        (out / f"{name}.off").write_text(
            "OFF\n%d %d 0\n" % (len(W), len(F)) + "".join("%.17g %.17g %.17g\n" % v for v in W) +
            "".join("3 %d %d %d\n" % f for f in F))


if __name__ == "__main__":
    main()
