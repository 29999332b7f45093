#!/usr/bin/env python3
"""Writes the robustness shapes of bench/run_robustness.sh as OFF files: simple inputs a user may
give INPUT= that the examples do not cover. Pure Python, deterministic.

  python3 scripts/make_shapes.py --out DIR

cube12         the unit cube as 12 triangles (a coarse CAD export without slivers)
two_triangles  the unit square as 2 triangles
strip20x1      a 20 x 1 rectangle, a 200 x 10 grid (a long, thin part)
cylinder_open  an open cylinder, radius 1, height 2, an 80 x 40 grid (a surface of revolution)
torus          a torus, radii 2 and 0.7, a 120 x 40 grid (closed, no features)
uvsphere       a unit UV sphere, 60 x 30, its poles welded (closed, fans at the poles)
mobius         a Moebius strip (not orientable: must be refused)
fan_disk       the unit disk as a fan of 64 slivers around its centre (a round disk: symmetric)
capsule        a cylinder of radius 1 and height 2 with hemispherical ends, 64 x 48, its poles
               welded (closed, no features, a surface of revolution with poles)
testtube       a unit hemisphere on an open cylinder of height 1.5, 64 x 40, its pole welded (a
               round disk taller than a hemisphere)
dome           a unit hemisphere, 60 x 15, its pole welded (a round disk that is not flat)
can            a closed cylinder, radius 1, height 3, as a coarse CAD export: a 32-gon prism,
               its caps fans of slivers (128 triangles)
"""
import argparse
import math
import pathlib


def grid(nu, nv, point, wrap_u=False, wrap_v=False):
    """An nu x nv grid of squares split into two triangles; point(u, v) for u, v in [0, 1]."""
    cu, cv = (nu if wrap_u else nu + 1), (nv if wrap_v else nv + 1)
    V = [point(i / nu, j / nv) for i in range(cu) for j in range(cv)]

    def at(i, j):
        return (i % cu) * cv + (j % cv)

    F = []
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            F += [(a, b, c), (a, c, d)]
    return V, F


def welded(V, F):
    """Merges coincident points (to 1e-9) and drops faces that collapse."""
    index, out, new = {}, [], []
    for v in V:
        key = tuple(round(c, 9) for c in v)
        if key not in index:
            index[key] = len(out)
            out.append(v)
        new.append(index[key])
    faces = [tuple(new[i] for i in f) for f in F]
    return out, [f for f in faces if len(set(f)) == 3]


def cube12():
    V = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    F = []
    for axis in range(3):
        for side in (0, 1):
            q = []
            for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0, 0, 0]
                p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = side, a, b
                q.append(p[0] * 4 + p[1] * 2 + p[2])
            if side == 0:
                q.reverse()
            F += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return V, F


def mobius(n=120, m=10):
    def point(u, v):
        w = (v - 0.5) * 0.5
        return ((1 + w * math.cos(math.pi * u)) * math.cos(2 * math.pi * u),
                (1 + w * math.cos(math.pi * u)) * math.sin(2 * math.pi * u),
                w * math.sin(math.pi * u))
    V, F = grid(n, m, point)
    # Glue u = 1 to u = 0 with the half twist: vertex (n, j) is vertex (0, m - j).
    remap = {n * (m + 1) + j: m - j for j in range(m + 1)}
    return V[:n * (m + 1)], [tuple(remap.get(i, i) for i in f) for f in F]


def fan_disk(n=64):
    V = [(0.0, 0.0, 0.0)] + [(math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), 0.0)
                             for i in range(n)]
    return V, [(0, 1 + i, 1 + (i + 1) % n) for i in range(n)]


def capsule(nu=64, nv=48):
    half = math.pi / 2
    length = 2 * half + 2  # the profile: quarter circle, straight side, quarter circle

    def point(u, v):
        s, t = v * length, 2 * math.pi * u
        if s < half:
            r, z = math.cos(s - half), math.sin(s - half)
        elif s < half + 2:
            r, z = 1.0, s - half
        else:
            r, z = math.cos(s - half - 2), 2 + math.sin(s - half - 2)
        return (r * math.cos(t), r * math.sin(t), z)

    return welded(*grid(nu, nv, point, True))


def testtube(nu=64, nv=40, height=1.5):
    length = height + math.pi / 2

    def point(u, v):
        s, t = v * length, 2 * math.pi * u
        r, z = (1.0, s) if s < height else (math.cos(s - height), height + math.sin(s - height))
        return (r * math.cos(t), r * math.sin(t), z)

    return welded(*grid(nu, nv, point, True))


def can(n=32, height=3.0):
    V = [(math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), z)
         for z in (0.0, height) for i in range(n)] + [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
    F = []
    for i in range(n):
        a, b = i, (i + 1) % n
        F += [(a, b, n + b), (a, n + b, n + a), (2 * n, b, a), (2 * n + 1, n + a, n + b)]
    return V, F


SHAPES = {
    "cube12": cube12,
    "two_triangles": lambda: grid(1, 1, lambda u, v: (u, v, 0.0)),
    "strip20x1": lambda: grid(200, 10, lambda u, v: (20 * u, v, 0.0)),
    "cylinder_open": lambda: grid(80, 40, lambda u, v: (math.cos(2 * math.pi * u),
                                                        math.sin(2 * math.pi * u), 2 * v), True),
    "torus": lambda: grid(120, 40, lambda u, v: (
        (2 + 0.7 * math.cos(2 * math.pi * v)) * math.cos(2 * math.pi * u),
        (2 + 0.7 * math.cos(2 * math.pi * v)) * math.sin(2 * math.pi * u),
        0.7 * math.sin(2 * math.pi * v)), True, True),
    "uvsphere": lambda: welded(*grid(60, 30, lambda u, v: (
        math.cos(2 * math.pi * u) * math.sin(math.pi * v),
        math.sin(2 * math.pi * u) * math.sin(math.pi * v), math.cos(math.pi * v)), True)),
    "capsule": capsule,
    "testtube": testtube,
    "dome": lambda: welded(*grid(60, 15, lambda u, v: (
        math.cos(2 * math.pi * u) * math.sin(math.pi * v / 2),
        math.sin(2 * math.pi * u) * math.sin(math.pi * v / 2), math.cos(math.pi * v / 2)), True)),
    "mobius": mobius,
    "can": can,
    "fan_disk": fan_disk,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="output directory")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name, make in SHAPES.items():
        V, F = make()
        (out / f"{name}.off").write_text(
            "OFF\n%d %d 0\n" % (len(V), len(F)) + "".join("%.17g %.17g %.17g\n" % v for v in V) +
            "".join("3 %d %d %d\n" % f for f in F))


if __name__ == "__main__":
    main()
