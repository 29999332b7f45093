"""Shared by bench/run_qe_convergence.sh and bench/run_qe_uniform_refinement.sh: reading state
arrays and comparing a QE on the square with the analytic one (paper eq. 7)."""
import math
import struct


def npy(path):
    """A float64 or int32 .npy file (version 1) as a flat list."""
    data = open(path, "rb").read()
    hlen = struct.unpack("<H", data[8:10])[0]
    header = eval(data[10:10 + hlen].decode("latin1"))  # a Python dict literal by the .npy spec
    n = 1
    for s in header["shape"]:
        n *= s
    fmt = {"<f8": "d", "<i4": "i"}[header["descr"]]
    return list(struct.unpack("<" + fmt * n, data[10 + hlen:10 + hlen + n * struct.calcsize(fmt)]))


def analytic_shape_error(state_dir, n):
    """(relative L2 error after the best scalar fit c, c) of the QE in state_dir/{prep,ops,qe}
    against a (cos k u + cos k v), k = n pi, a = -1 / (k^2 cos k), area-weighted."""
    V, f = npy(state_dir + "/prep/V.npy"), npy(state_dir + "/qe/f.npy")
    w = npy(state_dir + "/ops/vertex_area.npy")
    k = n * math.pi
    a = -1 / (k * k * math.cos(k))
    g = [a * (math.cos(k * V[3 * i]) + math.cos(k * V[3 * i + 1])) for i in range(len(f))]
    fg = sum(wi * x * y for wi, x, y in zip(w, f, g))
    gg = sum(wi * y * y for wi, y in zip(w, g))
    c = fg / gg
    err = math.sqrt(sum(wi * (x - c * y) ** 2 for wi, x, y in zip(w, f, g)) / (c * c * gg))
    return err, c
