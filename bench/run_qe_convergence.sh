#!/usr/bin/env bash
# The QE on the square under refinement (QE issue): shape error against the analytic QE at
# lambda = -(n pi)^2, and for lambda off the eigenvalues the change of the normalised shape between
# levels and the number of critical points. Level 0 is the shipped mesh; then
#   REFINE=midpoint (default): every triangle split 1:4 at its edge midpoints, LEVELS times
#     (default 3: 16k, 64k, 254k, 1.0M vertices; the mesh keeps its kind while h halves);
#   REFINE=bisection: prep-features' own longest-edge bisection with --refine-mu chosen so about
#     every edge is split once, then twice (95k, 379k vertices; a different kind of mesh).
#   bench/run_qe_convergence.sh
#   REFINE=bisection OPS_ARGS="--curve-fit-points 24" bench/run_qe_convergence.sh
set -euo pipefail
cd "$(dirname "$0")/.."
make -f Makefile.pipeline build >/dev/null
refine=${REFINE:-midpoint}
levels=${LEVELS:-3}
[ "$refine" = bisection ] && levels=2
root=bench/out/qe-convergence-$refine
mkdir -p $root
run_level() {  # lambda tag mesh prep-refinement-args...
  local d=$root/$2 mesh=$3
  shift 3
  build/bin/prep-features -q --mesh $mesh --out $d/prep --lambda $lam "$@"
  build/bin/build-operators -q --in $d/prep --out $d/ops ${OPS_ARGS:-}
  build/bin/solve-qe -q --in $d/ops --out $d/qe
  build/bin/extract-msc -q --in $d/qe --out $d/msc
  rm -rf $d/prep/F.npy $d/ops/[BDLW]*.npy  # keep what the table reads
}
if [ "$refine" = midpoint ]; then
  for level in $(seq 1 $levels); do
    [ -f $root/square-$level.off ] || /usr/bin/python3 -c "
import pathlib, sys; sys.path.insert(0, 'tests/cases')
from test_qe import midpoint_subdivision
midpoint_subdivision(pathlib.Path('examples/square/square.off'), pathlib.Path('$root/square-$level.off'), $level)"
  done
fi
lambdas="-157.91367041742973 -246.74011002723395 -355.30575843921689 -200 -400 -1000"
for lam in $lambdas; do
  k=$(/usr/bin/python3 -c "import math; print(math.sqrt(-($lam)))")
  rm -rf $root/L$lam-*
  run_level $lam L$lam-0 examples/square/square.off --refine none
  for level in $(seq 1 $levels); do
    if [ "$refine" = midpoint ]; then
      run_level $lam L$lam-$level $root/square-$level.off --refine none
    else  # thresholds mu pi / k = 0.0125 and 0.00625: below the 0.017 edges once, then twice
      mu=$(/usr/bin/python3 -c "import math; print(0.025 / 2 ** $level * $k / math.pi)")
      run_level $lam L$lam-$level examples/square/square.off --refine-mu $mu
    fi
  done
done
/usr/bin/python3 - $root $levels "$lambdas" <<'PY'
import json, math, sys
sys.path.insert(0, "bench")
sys.path.insert(0, "tests/cases")
from square_qe import analytic_shape_error, npy
from test_qe import normalised_shape_change
root = sys.argv[1]
def nodes(d):
    m = json.load(open(d + "/msc/manifest.json"))["metrics"]
    return m["n_minima"] + m["n_saddles"] + m["n_maxima"]
print("| lambda | level | vertices | shape error vs analytic (c) | shape change vs previous level | critical points |")
print("|---|---:|---:|---|---:|---:|")
for lam in sys.argv[3].split():
    k = math.sqrt(-float(lam)); n = round(k / math.pi)
    exact = abs(n * math.pi - k) < 1e-9
    prev = None
    for level in range(int(sys.argv[2]) + 1):
        d = f"{root}/L{lam}-{level}"
        f = npy(d + "/qe/f.npy")
        cell = "-"
        if exact:
            err, c = analytic_shape_error(d, n)
            cell = f"{100 * err:.2f}% ({c:.3f})"
        change = "-"
        if prev is not None:  # refinement keeps earlier vertices first: compare on them
            change = f"{normalised_shape_change(prev, f):.4f}"
        print(f"| {float(lam):.1f} | {level} | {len(f)} | {cell} | {change} | {nodes(d)} |")
        prev = f
PY
