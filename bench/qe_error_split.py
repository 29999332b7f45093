#!/usr/bin/python3
"""Which discretisation error holds the square's QE away from the analytic one at lambda = -(n pi)^2.

The exact QE g = a (cos k u + cos k v) leaves two residuals in the discrete problem
min ||(L - lambda I) f||^2 s.t. B f = C: the interior one r_L = (L - lambda I) g and the constraint
one r_B = B g - C. The error e = f - g is linear in them, so it splits into the part each drives:
  interior: min ||(L - lambda I) e + r_L||^2 s.t. B e = 0,
  rows of kind k: min ||(L - lambda I) e||^2 s.t. B e = -(r_B on the rows of kind k, 0 elsewhere).
Prints the shape error (relative L2 after the best scalar fit, as tests/cases/test_qe.py) of g
plus each part, and the residuals; then the rows' parts by distance from the nearest corner. Needs numpy and scipy (Debian's /usr/bin/python3).

  build/bin/prep-features --mesh examples/square/square.off --out /tmp/s/prep --lambda -355.30575843921689
  build/bin/build-operators --in /tmp/s/prep --out /tmp/s/ops
  build/bin/solve-qe --in /tmp/s/ops --out /tmp/s/qe
  bench/qe_error_split.py /tmp/s 6
"""
import math
import sys

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

KINDS = {0: "df/dn = 0", 1: "d2f/dn2 = 1", 2: "df/du = 0 (corners)", 3: "df/dv = 0 (corners)"}


def csr(ops, name, cols):
    d, i, p = (np.load(f"{ops}/{name}.{s}.npy") for s in ("data", "indices", "indptr"))
    return sp.csr_matrix((d, i, p), shape=(len(p) - 1, cols))


def main(root, n):
    ops = f"{root}/ops"
    V = np.load(f"{root}/prep/V.npy")
    f = np.load(f"{root}/qe/f.npy")
    w = np.load(f"{ops}/vertex_area.npy")
    L = csr(ops, "L", len(f))
    B = csr(ops, "B", len(f))
    C = np.load(f"{ops}/C.npy")
    kind = np.load(f"{ops}/constraint_kind.npy")
    k = n * math.pi
    g = -1 / (k * k * math.cos(k)) * (np.cos(k * V[:, 0]) + np.cos(k * V[:, 1]))

    def shape(x):
        c = np.sum(w * x * g) / np.sum(w * g * g)
        return math.sqrt(np.sum(w * (x - c * g) ** 2) / (c * c * np.sum(w * g * g))), c

    A = L + k * k * sp.identity(len(f))
    K = sp.bmat([[(A.T @ A), B.T], [B, None]]).tocsc()
    lu = sla.splu(K)

    def part(top, rows):
        return lu.solve(np.r_[top, rows])[:len(f)]

    r_L, r_B = A @ g, B @ g - C
    print(f"n = {n}: solve-qe's f: shape error {100 * shape(f)[0]:.2f}% (c {shape(f)[1]:.3f})")
    print(f"interior residual |r_L| / |lambda g| = {np.linalg.norm(r_L) / np.linalg.norm(k * k * g):.4f}")
    e = part(-A.T @ r_L, np.zeros(len(C)))
    print(f"  interior-driven part alone: {100 * shape(g + e)[0]:.2f}%")
    for kd in np.unique(kind):
        on = kind == kd
        e = part(np.zeros(len(f)), -np.where(on, r_B, 0.0))
        print(f"rows {KINDS.get(int(kd), kd)} ({on.sum()}): residual rms {np.sqrt(np.mean(r_B[on] ** 2)):.2e}, "
              f"max {np.abs(r_B[on]).max():.2e}; driven part alone: {100 * shape(g + e)[0]:.2f}%")
    e = part(np.zeros(len(f)), -r_B)
    print(f"  all constraint rows together: {100 * shape(g + e)[0]:.2f}%")
    # The same by where the rows are: distance of each row's vertex to the nearest corner.
    vertex = np.load(f"{ops}/constraint_vertex.npy")
    to_corner = np.linalg.norm(np.abs(V[vertex, :2]) - 1.0, axis=1)
    for lo, hi in [(0, 1e-9), (1e-9, 0.05), (0.05, 0.15), (0.15, 0.3), (0.3, np.inf)]:
        on = (to_corner >= lo) & (to_corner < hi)
        if on.any():
            e = part(np.zeros(len(f)), -np.where(on, r_B, 0.0))
            print(f"rows {lo:g}-{hi:g} from a corner ({on.sum()}): driven part alone: "
                  f"{100 * shape(g + e)[0]:.2f}%")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
