"""The best feature alignment that placing curve vertices alone can reach.

    /usr/bin/python3 bench/curve_alignment_bound.py RUN_DIR [QUAD_DIR]

RUN_DIR holds a pipeline run's states (prep/, and quad/ unless QUAD_DIR names another subdivide
state, e.g. RUN_DIR/quad-cc1 from bench/run_quad.sh). For every input curve, the quad mesh's
number of curve edges on it stays fixed. A dynamic programme then places their ends on the prep
polyline's vertices, with the curve's own ends fixed, to maximise the curve length that lies
within 1% of its chord's length from its chord. That is mesh-report's feature alignment, measured
against each edge's own stretch of curve (subdivide's `curve_alignment`).

The bound ignores quad shape, and it ignores the window that subdivide's align_curve_vertices
keeps each vertex in (0.4 of its edges). It prints the bound for each curve that misses 1, then
the bound over all curves, to compare with the subdivide manifest's `curve_alignment` (see
docs/DESIGN.md "subdivide: curve vertices slide onto their curves' bends").

Each curve is taken as one path in curve_vertices order, and a chord may span at most 3 times
the mean span of the polyline vertices. Needs numpy (Debian's /usr/bin/python3 with
python3-numpy).
"""
import sys

import numpy as np

TOLERANCE = 0.01  # mesh-report's: 1% of the edge's length
SAMPLES = 4  # per polyline segment, as mesh-report samples input curve edges


def aligned(pts, i, j):
    """Length of the polyline pts[i..j] within TOLERANCE * chord of the chord pts[i]-pts[j]."""
    a, b = pts[i], pts[j]
    ab = b - a
    length2 = ab @ ab
    if length2 == 0:
        return 0.0
    tol = TOLERANCE * np.sqrt(length2)
    seg_a, seg_b = pts[i:j], pts[i + 1:j + 1]
    piece = np.linalg.norm(seg_b - seg_a, axis=1) / SAMPLES
    total = 0.0
    for k in range(SAMPLES):
        p = seg_a + (k + 0.5) / SAMPLES * (seg_b - seg_a)
        t = np.clip(((p - a) @ ab) / length2, 0.0, 1.0)
        d = np.linalg.norm(a + t[:, None] * ab - p, axis=1)
        total += piece[d <= tol].sum()
    return total


def bound(pts, chords):
    """Largest aligned length of pts split into `chords` chords between its vertices."""
    n = len(pts)
    span = max(2, int(3 * n / chords) + 2)
    best = np.full((chords + 1, n), -np.inf)
    best[0, 0] = 0.0
    gain = {}
    for m in range(1, chords + 1):
        for j in range(1, n):
            for i in range(max(0, j - span + 1), j):
                if best[m - 1, i] == -np.inf:
                    continue
                if (i, j) not in gain:
                    gain[(i, j)] = aligned(pts, i, j)
                best[m, j] = max(best[m, j], best[m - 1, i] + gain[(i, j)])
    return best[chords, n - 1]


def main(run, quad):
    load = lambda state, name: np.load(f"{state}/{name}.npy")
    V = load(f"{run}/prep", "V")
    offsets, vertices = load(f"{run}/prep", "curve_offsets"), load(f"{run}/prep", "curve_vertices")
    chords_per_curve = np.bincount(load(quad, "curve_edge_curve"), minlength=len(offsets) - 1)
    total = reachable = 0.0
    for c in range(len(offsets) - 1):
        pts = V[vertices[offsets[c]:offsets[c + 1]]]
        chords = int(chords_per_curve[c])
        length = np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()
        if chords == 0 or length == 0:
            continue
        b = bound(pts, chords)
        total += length
        reachable += b
        if b < length * (1 - 1e-9):
            print(f"curve {c}: length {length:.4f}, {chords} chords, bound {b / length:.3f}")
    print(f"bound over all curves: {reachable / total:.4f}" if total > 0 else "no curves")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__.split("\n\n")[1])
    main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else f"{sys.argv[1]}/quad")
