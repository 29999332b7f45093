#!/usr/bin/env python3
"""What the travel search could reach on the topology alone (docs/DESIGN.md "subdivide: irregular
vertices travel to a partner"): greedy sweeps of breadth-first sequences of edge rotations that
keep the number of irregular vertices until the last lowers it, with no geometry test.
Usage: bench/topology_travel_bound.py <quad state dir> [depth=6] [rings=5]
(fandisk's bench/out/fandisk/quad: from the twelfth session's 60, 50 at depth 4, 47 at 6, 46 at 12;
from this session's 55, 47 at 6)."""
import numpy as np, sys, collections, itertools
d = sys.argv[1]
D = int(sys.argv[2]) if len(sys.argv) > 2 else 6
R = int(sys.argv[3]) if len(sys.argv) > 3 else 5
Q = [list(map(int, q)) for q in np.load(d + '/Q.npy')]
nv = np.load(d + '/V.npy').shape[0]
corner = set(np.load(d + '/corners.npy').tolist())
curve = set(tuple(sorted(map(int, e))) for e in np.load(d + '/curve_edges.npy'))
vq = collections.defaultdict(set)
for i, q in enumerate(Q):
    for v in q: vq[v].add(i)
def rot(q, v):
    k = q.index(v); return q[k:] + q[:k]
def qedge(a, b):
    for i in vq[a]:
        if rot(Q[i], a)[1] == b: return i
    return -1
bnd = set()
for i, q in enumerate(Q):
    for k in range(4):
        a, b = q[k], q[(k + 1) % 4]
        if qedge(b, a) < 0: bnd.add(a); bnd.add(b)
def val(v): return len(vq[v]) + (v in bnd)
def irr(v, va=None):
    if v in corner: return 0
    va = val(v) if va is None else va
    return 0 if va == (3 if v in bnd else 4) else 1
def nbrs(v):
    r = set()
    for i in vq[v]:
        s = rot(Q[i], v); r.add(s[1]); r.add(s[3])
    return r
def rotation(p, q, choice):
    if tuple(sorted((p, q))) in curve: return None
    if p in corner or q in corner or val(p) < 4 or val(q) < 4: return None
    a_, b_ = qedge(p, q), qedge(q, p)
    if a_ < 0 or b_ < 0: return None
    A = rot(Q[a_], p); B = rot(Q[b_], q)
    a, b, c, dd = A[2], A[3], B[2], B[3]
    if len({p, c, dd, q, a, b}) < 6: return None
    if choice == 0: na, nb, g = [c, dd, q, a], [a, b, p, c], (c, a)
    else: na, nb, g = [dd, q, a, b], [b, p, c, dd], (dd, b)
    if g[0] in corner or g[1] in corner or g[1] in nbrs(g[0]): return None
    return (a_, b_, Q[a_][:], Q[b_][:], na, nb, (p, q), g)
def setq(i, to):
    for v in Q[i]: vq[v].discard(i)
    Q[i] = to[:]
    for v in to: vq[v].add(i)
def apply(r): setq(r[0], r[4]); setq(r[1], r[5])
def undo(r): setq(r[0], r[2]); setq(r[1], r[3])
def dcount(r):
    ch = 0
    for l in r[6]: ch += irr(l, val(l) - 1) - irr(l)
    for g in r[7]: ch += irr(g, val(g) + 1) - irr(g)
    return ch
def count(): return sum(irr(v) for v in range(nv))
def ring(v, R):
    reg = {v}; fr = [v]
    for _ in range(R):
        nx = []
        for u in fr:
            for w in nbrs(u):
                if w not in reg: reg.add(w); nx.append(w)
        fr = nx
    return reg
def search(s):
    reg = ring(s, R)
    key0 = frozenset((v, val(v)) for v in reg if irr(v))
    seen = {key0}
    layer = [[]]
    for depth in range(D):
        nxt = []
        for path in layer:
            for r in path: apply(r)
            irrs = [v for v in reg if irr(v)]
            cand = set()
            for v in irrs:
                for w in nbrs(v):
                    if w in reg: cand.add((v, w))
                    # edges of v's quads not at v (v is a gained end)
                for i in vq[v]:
                    qq = Q[i]
                    for k in range(4):
                        a, b = qq[k], qq[(k + 1) % 4]
                        if a in reg and b in reg: cand.add((a, b))
            cand = sorted(set(tuple(sorted(e)) for e in cand))
            for (p, q) in cand:
                for ch in (0, 1):
                    r = rotation(p, q, ch)
                    if r is None: continue
                    if any(x not in reg for x in r[4] + r[5]): continue
                    dc = dcount(r)
                    if dc > 0: continue
                    apply(r)
                    if dc < 0:
                        undo(r)
                        for rr in reversed(path): undo(rr)
                        return path + [r]
                    key = frozenset((v, val(v)) for v in reg if irr(v))
                    undo(r)
                    if key in seen: continue
                    seen.add(key); nxt.append(path + [r])
            for rr in reversed(path): undo(rr)
        layer = nxt
        if not layer: break
    return None
print('start', count())
hist = collections.Counter()
for sweep in range(20):
    kept = 0
    for v in range(nv):
        if not irr(v): continue
        p = search(v)
        if p:
            for r in p: apply(r)
            kept += 1; hist[len(p)] += 1
    print('sweep', sweep, 'kept', kept, 'count', count(), dict(sorted(hist.items())))
    if not kept: break
