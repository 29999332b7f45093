#!/usr/bin/env bash
# The QE on the square against the analytic QE (paper eq. 7) under uniform refinement: meshes of
# the same kind as examples/square (gmsh Frontal-Delaunay, uniform target edge h) at h = 0.0172
# (the shipped mesh's generator and size), 0.0086 and 0.0043, so the mesh quality stays the same
# while h halves (bench/run_qe_convergence.sh refines by bisection instead, which changes it).
#   bench/run_qe_uniform_refinement.sh            (needs the gmsh program: apt-get install gmsh)
#   OPS_ARGS="--curve-fit-radius 1.4" bench/run_qe_uniform_refinement.sh
# Prints a Markdown table: n, h, vertices, relative L2 shape error after the best scalar fit c, c.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v gmsh >/dev/null || { echo "run_qe_uniform_refinement.sh: needs gmsh" >&2; exit 2; }
make -f Makefile.pipeline build >/dev/null
root=bench/out/qe-uniform
mkdir -p $root
cat > $root/square.geo <<'GEO'
SetFactory("OpenCASCADE");
Rectangle(1) = {-1, -1, 0, 2, 2};
Mesh.Algorithm = 6;
Mesh.CharacteristicLengthMin = h;
Mesh.CharacteristicLengthMax = h;
Mesh.MshFileVersion = 2.2;
General.NumThreads = 1;
GEO
for h in 0.0172 0.0086 0.0043; do
  [ -f $root/square-$h.off ] && continue
  gmsh $root/square.geo -2 -setnumber h $h -o $root/square-$h.msh >/dev/null
  /usr/bin/python3 - $root/square-$h.msh $root/square-$h.off <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("$Nodes"); n = int(lines[i + 1])
ids, xyz = {}, []
for k in range(n):
    t = lines[i + 2 + k].split()
    ids[int(t[0])] = k
    xyz.append((float(t[1]), float(t[2]), float(t[3])))
j = lines.index("$Elements"); m = int(lines[j + 1])
tris = []
for k in range(m):
    t = lines[j + 2 + k].split()
    if t[1] != "2":
        continue
    a, b, c = (ids[int(x)] for x in t[-3:])
    (xa, ya, _), (xb, yb, _), (xc, yc, _) = xyz[a], xyz[b], xyz[c]
    if (xb - xa) * (yc - ya) - (yb - ya) * (xc - xa) < 0:
        b, c = c, b  # counter-clockwise seen from +z
    tris.append((a, b, c))
with open(sys.argv[2], "w") as out:
    out.write(f"OFF\n{len(xyz)} {len(tris)} 0\n")
    out.writelines(f"{x!r} {y!r} 0\n" for x, y, _ in xyz)
    out.writelines(f"3 {a} {b} {c}\n" for a, b, c in tris)
PY
done
for n in 4 5 6; do
  lam=$(/usr/bin/python3 -c "import math; print(-($n * math.pi) ** 2)")
  for h in 0.0172 0.0086 0.0043; do
    d=$root/n$n-h$h
    build/bin/prep-features -q --mesh $root/square-$h.off --out $d/prep --lambda $lam --refine none
    build/bin/build-operators -q --in $d/prep --out $d/ops ${OPS_ARGS:-}
    build/bin/solve-qe -q --in $d/ops --out $d/qe
  done
done
/usr/bin/python3 - $root <<'PY'
import sys
sys.path.insert(0, "bench")
from square_qe import analytic_shape_error, npy
root = sys.argv[1]
print("| n | h | vertices | shape error | c |")
print("|---:|---:|---:|---:|---:|")
for n in (4, 5, 6):
    for h in ("0.0172", "0.0086", "0.0043"):
        d = f"{root}/n{n}-h{h}"
        err, c = analytic_shape_error(d, n)
        print(f"| {n} | {h} | {len(npy(d + '/qe/f.npy'))} | {100 * err:.2f}% | {c:.3f} |")
PY
