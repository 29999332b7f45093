#!/usr/bin/env bash
# The QE on the square under refinement (QE issue): shape error against the analytic QE at
# lambda = -(n pi)^2, and for lambda off the eigenvalues the change of the normalised shape between
# levels and the number of critical points. Levels: the shipped mesh, and prep-features'
# refinement with --refine-mu chosen so about every edge is split once, then twice.
#   bench/run_qe_convergence.sh
#   OPS_ARGS="--curve-fit-points 24" bench/run_qe_convergence.sh   (other build-operators options)
set -euo pipefail
cd "$(dirname "$0")/.."
make -f Makefile.pipeline build >/dev/null
root=bench/out/qe-convergence
run_level() {  # lambda tag mu
  local d=$root/$2
  build/bin/prep-features -q --mesh examples/square/square.off --out $d/prep --lambda $1 --refine-mu $3
  build/bin/build-operators -q --in $d/prep --out $d/ops ${OPS_ARGS:-}
  build/bin/solve-qe -q --in $d/ops --out $d/qe
  build/bin/extract-msc -q --in $d/qe --out $d/msc
}
for lam in -157.91367041742973 -355.30575843921689 -400; do
  k=$(/usr/bin/python3 -c "import math; print(math.sqrt(-($lam)))")
  # Thresholds mu pi / k = 0.0125 and 0.00625: below the 0.017 edges once, then twice.
  mu1=$(/usr/bin/python3 -c "import math; print(0.0125 * $k / math.pi)")
  mu2=$(/usr/bin/python3 -c "import math; print(0.00625 * $k / math.pi)")
  run_level $lam L$lam-0 0.25
  run_level $lam L$lam-1 $mu1
  run_level $lam L$lam-2 $mu2
done
/usr/bin/python3 - $root <<'PY'
import json, math, sys
sys.path.insert(0, "bench")
from square_qe import analytic_shape_error, npy
root = sys.argv[1]
def nodes(d):
    m = json.load(open(d + "/msc/manifest.json"))["metrics"]
    return m["n_minima"] + m["n_saddles"] + m["n_maxima"]
print("| lambda | level | vertices | shape error vs analytic (c) | shape change vs previous level | critical points |")
print("|---|---:|---:|---|---:|---:|")
for lam in ["-157.91367041742973", "-355.30575843921689", "-400"]:
    k = math.sqrt(-float(lam)); n = round(k / math.pi)
    exact = abs(n * math.pi - k) < 1e-9
    prev = None
    for level in range(3):
        d = f"{root}/L{lam}-{level}"
        f = npy(d + "/qe/f.npy")
        cell = "-"
        if exact:
            err, c = analytic_shape_error(d, n)
            cell = f"{100 * err:.2f}% ({c:.3f})"
        change = "-"
        if prev is not None:  # refinement keeps earlier vertices first: compare on them
            m = len(prev)
            na = math.sqrt(sum(x * x for x in prev)); nb = math.sqrt(sum(x * x for x in f[:m]))
            s = 1 if sum(x * y for x, y in zip(prev, f)) >= 0 else -1
            change = f"{math.sqrt(sum((x / na - s * y / nb) ** 2 for x, y in zip(prev, f[:m]))):.4f}"
        print(f"| {float(lam):.1f} | {level} | {len(f)} | {cell} | {change} | {nodes(d)} |")
        prev = f
PY
